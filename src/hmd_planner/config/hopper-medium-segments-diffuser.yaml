# Diffuser on hopper-medium's 10-step segments (the extendable setting's D0): states and actions
# over 8 steps (the longest horizon the segments hold that halves cleanly), the first state
# inpainted, Gaussian normalisation, x0 prediction and action weight 10 as Diffuser's locomotion
# config (its horizon 32 needs longer trajectories than D0 has). Diffuser's U-Net has four
# resolutions (1, 2, 4, 8) for 32 steps; 8 steps take three, which costs a quarter of the time
# per step on these cores (7.5 steps/s with four at batch 32).
kind: diffusion
out: data/models/hopper-medium-segments-diffuser/diffusion
datasets: [data/hopper-medium-segments.bag]
normalizer: gaussian
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 0}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false, action_weight: 10}
  condition: start
  levels:
    - level: 0
      window: {horizon: 8, stride: 1, include_actions: true}
trainer:
  steps: 200000
  batch: 32
  learning_rate: 5.0e-4
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
