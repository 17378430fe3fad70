# PTE stitcher for hopper-medium's 10-step segments (the extendable setting's D0): a Diffuser over
# whole segments, observations only (the bridge's actions come from inverse dynamics). A bridge
# pins the source's last state at index 0 and, refined, the target's first k + 1 states at the
# tail (k <= 3, config/locomotion-pte.yaml), so those patterns are trained here. Gaussian
# normalisation and 20 diffusion steps as Diffuser's locomotion models; a 10-state window halves
# once ([1, 2]).
kind: diffusion
out: data/models/hopper-medium-segments-pte/stitcher
datasets: [data/hopper-medium-segments.bag]
normalizer: gaussian
network:
  unet: {base_dim: 32, dim_mults: [1, 2], kernel_size: 5, num_levels: 0}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false}
  levels:
    - level: 0
      window: {horizon: 10, stride: 1, include_actions: false}
      conditions:
        - [0]
        - [0, 9]
        - [0, 8, 9]
        - [0, 7, 8, 9]
        - [0, 6, 7, 8, 9]
trainer:
  steps: 20000
  batch: 64
  learning_rate: 5.0e-4
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  grad_clip: 1.0
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
