# Experiment: the shipped HM-Diffuser recipe (maze2d-large-hmd.yaml) with mixed-level batches:
# every batch of 64 holds all three levels (22/21/21 windows, each share with its own
# conditioning pattern) instead of one level drawn per batch, so no Adam step sees only one
# level. Continued for 20,000 steps from the 98,000-step model trained with single-level
# batches (results: docs/results-maze2d-large.md, "Measurements"):
#   cp -r models/maze2d-large-hmd models/maze2d-large-hmd-mixed  (the 98k run, with checkpoint/)
#   make train CONFIG=src/hmd_planner/config/maze2d-large-hmd-mixed.yaml RESUME=1
kind: diffusion
out: models/maze2d-large-hmd-mixed/diffusion
datasets: [data/maze2d-large-standard.bag]
normalizer: limits
network:
  level_batches: mixed
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 3}
  diffusion: {n_steps: 256, predict_epsilon: false, clip_denoised: true}
  levels:
    - level: 1
      window: {horizon: 28, stride: 1, include_actions: false}
      conditions: [[0, 26], [0, 5, 10, 15, 20, 25]]
    - level: 2
      window: {horizon: 28, stride: 5, include_actions: false}
      conditions: [[0, 26], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27]]
    - level: 3
      window: {horizon: 28, stride: 15, include_actions: false}
      conditions: [[0, 26]]
# Plan validity at every checkpoint: 32 held-out Multi2D start-goal pairs planned from level 3
# with DDIM 10 (the shipped planner's layout and steps) -> plan_validity.csv beside train_log.csv.
validity: {strides: [1, 5, 15], top_intervals: 26, window: 28, pairs: 32, seed: 1000000, steps: 10}
trainer:
  steps: 118000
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
