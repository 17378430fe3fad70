# Experiment (issue 21, 2026-12-23): extendable Large HM-Diffuser-X with its dense level (stride 1)
# learning from D0 and its upper levels from the 5 Linear PTE rounds (data per level, as the
# locomotion HM-Diffuser-X rows do); otherwise the committed hmd-x row's recipe and 85,200 steps.
# Results: docs/reproduce.md ("Data per level on Large"). Run:
#   ROW=data scripts/reproduce maze2d-large    # D0 and the PTE rounds into data/reproduce-maze2d-large
#   catkin_ws/devel/lib/hmd_planner/hmd_train --config src/hmd_planner/config/maze2d-large-hmd-x-dense-d0.yaml
# then a copy of src/hmd_planner/models/extendable/maze2d-large/hmd-x with this diffusion network
# (hmd_pack_model --dtype fp16) scored by hmd_eval --seeds 200 --task <single|multi>.
kind: diffusion
out: data/large-hmdx-perlevel/diffusion
datasets: [data/reproduce-maze2d-large/pte-linear/round-01.bag, data/reproduce-maze2d-large/pte-linear/round-02.bag, data/reproduce-maze2d-large/pte-linear/round-03.bag, data/reproduce-maze2d-large/pte-linear/round-04.bag, data/reproduce-maze2d-large/pte-linear/round-05.bag]
normalizer: limits
trajectories: joined
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 3}
  diffusion: {n_steps: 256, predict_epsilon: false, clip_denoised: true}
  levels:
    - level: 1
      window: {horizon: 40, stride: 1, include_actions: false}
      conditions: [[0, 38], [0, 5, 10, 15, 20, 25, 30, 35]]
      datasets: [data/reproduce-maze2d-large/d0.bag]
    - level: 2
      window: {horizon: 40, stride: 5, include_actions: false}
      conditions: [[0, 38], [0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36, 39]]
    - level: 3
      window: {horizon: 40, stride: 15, include_actions: false}
      conditions: [[0, 38]]
validity: {strides: [1, 5, 15], top_intervals: 38, window: 40, pairs: 32, seed: 1000000, steps: 10}
trainer: {steps: 85200, batch: 64, learning_rate: 5.0e-4, ema_decay: 0.995, ema_start: 1000, ema_every: 10, grad_clip: 1.0, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
