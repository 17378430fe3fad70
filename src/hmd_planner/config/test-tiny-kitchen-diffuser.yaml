# The tiny return-guided Diffuser shipped for the kitchen rostest
# (src/hmd_planner/test/models/tiny-kitchen-diffuser): 8-step windows of states and actions cut
# from 10-step segments of kitchen-partial, the first state inpainted. Reproduce with
# `scripts/make-test-models kitchen`.
kind: diffusion
out: src/hmd_planner/test/models/tiny-kitchen-diffuser/diffusion
datasets: [data/kitchen-partial-segments-tiny.bag]
normalizer: gaussian
network:
  unet: {base_dim: 16, dim_mults: [1, 2], kernel_size: 5, num_levels: 0}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false, action_weight: 10}
  condition: start
  levels:
    - {level: 0, window: {horizon: 8, stride: 1, include_actions: true}}
trainer: {steps: 2000, batch: 64, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
