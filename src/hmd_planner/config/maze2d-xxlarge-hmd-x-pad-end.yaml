# Experiment (issue 21, 2026-12-24): the extendable XXLarge HM-Diffuser-X row's recipe with its top
# level (28 states at stride 45, 1,216 steps) allowed to run 9 states past a trajectory's end
# (`pad_end: 9`: those states repeat the trajectory's last one), so that every trajectory of at
# least 811 steps holds top-level windows, not only the 1,377 of rounds 6-7 that hold 1,216; the
# short ones teach "arrive, then stay" at the goal pins 18 / 22 / 26. Fine-tuned from the row's
# network (113,400 steps) to step 133,400 with a fresh optimiser. Measured 2026-12-24: 29.8 / 31.3
# at 12 plans against the row's 30.4 / 31.9, more arrivals but later (docs/reproduce.md, "Window
# padding on XXLarge's top level"). Run from the repository root:
#   ROW=data scripts/reproduce maze2d-xxlarge   # regenerates D0 and the 7 PTE rounds
#   catkin_ws/devel/lib/hmd_planner/hmd_train --from-model \
#     src/hmd_planner/models/extendable/maze2d-xxlarge/hmd-x/diffusion --steps 133400 \
#     --config src/hmd_planner/config/maze2d-xxlarge-hmd-x-pad-end.yaml
# then a copy of the hmd-x planner with this network (hmd_pack_model --dtype fp16) scored by
# hmd_eval --seeds 200 --task single|multi.
kind: diffusion
out: data/maze2d-xxlarge-hmd-x-pad-end/diffusion
datasets: [data/reproduce-maze2d-xxlarge/pte-linear/round-01.bag, data/reproduce-maze2d-xxlarge/pte-linear/round-02.bag,
  data/reproduce-maze2d-xxlarge/pte-linear/round-03.bag, data/reproduce-maze2d-xxlarge/pte-linear/round-04.bag,
  data/reproduce-maze2d-xxlarge/pte-linear/round-05.bag, data/reproduce-maze2d-xxlarge/pte-linear/round-06.bag,
  data/reproduce-maze2d-xxlarge/pte-linear/round-07.bag]
normalizer: limits
trajectories: joined
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 4}
  diffusion: {n_steps: 256, predict_epsilon: false, clip_denoised: true}
  levels:
  - level: 1
    window: {horizon: 28, stride: 1, include_actions: false}
    conditions: [[0, 18], [0, 22], [0, 26], [0, 5, 10, 15, 20, 25], [0, 5, 10, 15, 20, 25], [0, 5, 10, 15, 20, 25]]
  - level: 2
    window: {horizon: 28, stride: 5, include_actions: false}
    conditions: [[0, 18], [0, 22], [0, 26], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27]]
  - level: 3
    window: {horizon: 28, stride: 15, include_actions: false}
    conditions: [[0, 18], [0, 22], [0, 26], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27]]
  - level: 4
    window: {horizon: 28, stride: 45, include_actions: false, pad_end: 9}
    conditions: [[0, 18], [0, 22], [0, 26]]
validity: {strides: [1, 5, 15, 45], top_intervals: 26, window: 28, pairs: 32, seed: 1000000, steps: 10}
trainer: {steps: 133400, batch: 64, learning_rate: 5.0e-4, ema_decay: 0.995, ema_start: 1000, ema_every: 10, grad_clip: 1.0, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
