# PTE stitcher for maze2d-xxlarge: a Diffuser over 80-state windows of the base set D0. A bridge starts
# from the source's last states (pinned at the head when sampling; training pins index 0); the
# refined bridge also pins the target's first k + 1 states at the tail (k <= 15), so those
# patterns are trained here too. Inpainting fixes any pattern at sampling time.
kind: diffusion
out: models/maze2d-xxlarge-pte/stitcher
datasets: [data/maze2d-xxlarge-base.bag]
normalizer: limits
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 0}
  diffusion: {n_steps: 256, predict_epsilon: false, clip_denoised: true}
  levels:
    - level: 0
      window: {horizon: 80, stride: 1, include_actions: false}
      conditions:
        - [0]
        - [0, 79]
        - [0, 76, 77, 78, 79]
        - [0, 72, 73, 74, 75, 76, 77, 78, 79]
        - [0, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79]
trainer:
  steps: 60000
  batch: 64
  learning_rate: 5.0e-4
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  grad_clip: 1.0
  log_every: 100
  checkpoint_every: 1000
  seed: 0
  threads: 2
