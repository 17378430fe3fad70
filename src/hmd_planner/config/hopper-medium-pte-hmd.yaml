# HM-Diffuser-X for hopper-medium: ONE level-conditioned U-Net for the seed's Gym-MuJoCo levels
# j = (1, 4), trained on the union of the three Exponential PTE rounds grown from the 10-step
# segments (docs/pte-locomotion.md). Every window holds 8 states: a top-level plan spans 7 x 4 =
# 28 steps from the start (objective return: guided by the top level's value head), and a
# refinement window pins two consecutive top-level subgoals at indices 0 and 4.
kind: diffusion
out: data/models/hopper-medium-pte-hmd/diffusion
datasets:
  - data/hopper-medium-segments-pte-exponential/round-01.bag
  - data/hopper-medium-segments-pte-exponential/round-02.bag
  - data/hopper-medium-segments-pte-exponential/round-03.bag
normalizer: gaussian
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 2}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false}
  levels:
    - level: 1
      window: {horizon: 8, stride: 1, include_actions: false}
      conditions: [[0], [0, 4]]
    - level: 2
      window: {horizon: 8, stride: 4, include_actions: false}
      conditions: [[0]]
trainer:
  steps: 200000
  batch: 32
  learning_rate: 5.0e-4
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  grad_clip: 1.0
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
