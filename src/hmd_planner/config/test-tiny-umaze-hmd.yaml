# The tiny HM-Diffuser shipped for the planner rostests (src/hmd_planner/test/models/tiny-umaze-hmd):
# strides (1, 2, 4), 8-state windows, 6 top intervals. Reproduce with scripts/make-test-models.
kind: diffusion
out: src/hmd_planner/test/models/tiny-umaze-hmd/diffusion
datasets: [data/maze2d-umaze-standard.bag]
normalizer: limits
network:
  unet: {base_dim: 16, dim_mults: [1, 2], kernel_size: 5, num_levels: 3}
  diffusion: {n_steps: 20}
  levels:
    - {level: 1, window: {horizon: 8, stride: 1, include_actions: false}, conditions: [[0, 6], [0, 2, 4, 6]]}
    - {level: 2, window: {horizon: 8, stride: 2, include_actions: false}, conditions: [[0, 6], [0, 2, 4, 6]]}
    - {level: 3, window: {horizon: 8, stride: 4, include_actions: false}, conditions: [[0, 6]]}
trainer: {steps: 1500, batch: 64, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 1500, seed: 0, threads: 1}
