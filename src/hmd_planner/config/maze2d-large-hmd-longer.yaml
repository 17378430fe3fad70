# Experiment (issue 21 item 4, 2026-12-23): the shipped HM-Diffuser's recipe (maze2d-large-hmd-joined.yaml)
# trained on from its 128,000-step weights to 150,000 with a fresh optimiser, to measure what
# training length buys (results: docs/results-maze2d-large.md, "Where the paper-protocol gap sits"):
#   make collect SCENE=maze2d-large KIND=standard
#   catkin_ws/devel/lib/hmd_planner/hmd_train --config src/hmd_planner/config/maze2d-large-hmd-longer.yaml \
#     --from-model src/hmd_planner/models/maze2d-large-hmd/diffusion --steps 150000
# then a copy of the shipped planner with this diffusion network, scored with hmd_eval.
kind: diffusion
out: data/large-hmd-longer/diffusion
datasets: [data/maze2d-large-standard.bag]
normalizer: limits
trajectories: joined
network:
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
validity: {strides: [1, 5, 15], top_intervals: 26, window: 28, pairs: 32, seed: 1000000, steps: 10}
trainer:
  steps: 150000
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
