# Experiment (issue 21, 2026-12-23): the standard-data Large HM-Diffuser row's diffusion network
# (85,200 steps) trained 10,000 steps more with a fresh optimiser, the row's own conditions: the
# control, with the same 10,000 steps and fresh optimiser and the goal pinned at index 38 only.
# Results: docs/reproduce.md ("Several goal spans"). Run from the repository root:
#   ROW=data scripts/reproduce maze2d-large-standard   # regenerates D0
#   catkin_ws/devel/lib/hmd_planner/hmd_train --from-model \
#     src/hmd_planner/models/standard-table/maze2d-large/hmd/diffusion --steps 95200 \
#     --config src/hmd_planner/config/maze2d-large-standard-hmd-single-pin.yaml
# then hmd_pack_model --dtype fp16 into a planner beside the row's depth and inverse-dynamics heads
# (src/hmd_planner/models/experiments/maze2d-large-standard-multi-pin, committed in 4697fee and
# out of the tree since 2026-12-24: git checkout 4697fee -- <that dir> restores the multi-pin one).
kind: diffusion
out: data/maze2d-large-standard-single-pin/diffusion
datasets: [data/reproduce-maze2d-large-standard/d0.bag]
normalizer: limits
trajectories: joined
network:
  unet:
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 3
  diffusion: {n_steps: 256, predict_epsilon: false, clip_denoised: true}
  levels:
  - level: 1
    window: {horizon: 40, stride: 1, include_actions: false}
    conditions:
    - [0, 38]
    - [0, 5, 10, 15, 20, 25, 30, 35]
  - level: 2
    window: {horizon: 40, stride: 5, include_actions: false}
    conditions:
    - [0, 38]
    - [0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36, 39]
  - level: 3
    window: {horizon: 40, stride: 15, include_actions: false}
    conditions:
    - [0, 38]
validity:
  strides: [1, 5, 15]
  top_intervals: 38
  window: 40
  pairs: 32
  seed: 1000000
  steps: 10
trainer: {steps: 95200, batch: 64, learning_rate: 0.0005, ema_decay: 0.995, ema_start: 1000, ema_every: 10,
  grad_clip: 1.0, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
