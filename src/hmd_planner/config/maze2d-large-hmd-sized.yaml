# Experiment: the shipped HM-Diffuser recipe (maze2d-large-hmd.yaml) with every goal index and
# every partial refinement window, so a plan can be sized to a step budget (PlanRequest
# budget_steps). A top-level plan puts the goal at index k <= 26; a refinement window pins c
# parent subgoals at every m-th index (m = 5 at level 1, 3 at level 2), c = 1 .. 27 / m, as the
# last, shorter window of a level does. Each batch trains one level with one pattern drawn
# uniformly. Continued from the shipped 54k-step model (results: docs/results-maze2d-large.md, "Measurements"):
#   cp -r src/hmd_planner/models/maze2d-large-hmd models/maze2d-large-hmd-sized  (with checkpoint/)
#   make train CONFIG=src/hmd_planner/config/maze2d-large-hmd-sized.yaml RESUME=1
kind: diffusion
out: models/maze2d-large-hmd-sized/diffusion
datasets: [data/maze2d-large-standard.bag]
normalizer: limits
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 3}
  diffusion: {n_steps: 256, predict_epsilon: false, clip_denoised: true}
  levels:
    - level: 1
      window: {horizon: 28, stride: 1, include_actions: false}
      conditions: [[0, 2], [0, 4], [0, 6], [0, 8], [0, 10], [0, 12], [0, 14], [0, 16], [0, 18], [0, 20], [0, 22], [0, 24], [0, 26], [0, 5], [0, 5, 10], [0, 5, 10, 15], [0, 5, 10, 15, 20], [0, 5, 10, 15, 20, 25]]
    - level: 2
      window: {horizon: 28, stride: 5, include_actions: false}
      conditions: [[0, 6], [0, 8], [0, 10], [0, 12], [0, 14], [0, 16], [0, 18], [0, 20], [0, 22], [0, 24], [0, 26], [0, 3], [0, 3, 6], [0, 3, 6, 9], [0, 3, 6, 9, 12], [0, 3, 6, 9, 12, 15], [0, 3, 6, 9, 12, 15, 18], [0, 3, 6, 9, 12, 15, 18, 21], [0, 3, 6, 9, 12, 15, 18, 21, 24], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27]]
    - level: 3
      window: {horizon: 28, stride: 15, include_actions: false}
      conditions: [[0, 9], [0, 11], [0, 13], [0, 15], [0, 17], [0, 19], [0, 21], [0, 23], [0, 25], [0, 26]]
# Plan validity at every checkpoint: 32 held-out Multi2D start-goal pairs planned from level 3
# with DDIM 10 (the shipped planner's layout and steps) -> plan_validity.csv beside train_log.csv.
validity: {strides: [1, 5, 15], top_intervals: 26, window: 28, pairs: 32, seed: 1000000, steps: 10}
trainer:
  steps: 66000
  batch: 64
  learning_rate: 5.0e-4
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  grad_clip: 1.0
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 2
