# The tiny return-guided Diffuser shipped for the locomotion rostest
# (src/hmd_planner/test/models/tiny-hopper-diffuser): 8-step windows of states and actions, the
# first state inpainted. Reproduce with `scripts/make-test-models hopper`.
kind: diffusion
out: src/hmd_planner/test/models/tiny-hopper-diffuser/diffusion
datasets: [data/hopper-expert-tiny.bag]
normalizer: gaussian
network:
  unet: {base_dim: 16, dim_mults: [1, 2], kernel_size: 5, num_levels: 0}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false, action_weight: 10}
  condition: start
  levels:
    - {level: 0, window: {horizon: 8, stride: 1, include_actions: true}}
trainer: {steps: 2000, batch: 64, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
