format: hmd_model/1
kind: value
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.036149586558199963, 0.22126940308631718, 0.00011209885649864784, 1.2364806528579706, -0.0049714355038571875, -0.44920038089031633, -0.16491717924001512, 0.22717674513931088, 2.0940690941089191, 0.025367583034275616, 0.11115178680162455, -0.20586126833426074, -0.17800820332367737, -1.0563118293440141]
  scale: [0.37803651424589907, 0.58244633202513107, 0.75264198059984855, 0.12976589498460828, 0.065425039274697144, 0.21925132084859028, 0.20040076546682473, 0.53075026210577314, 0.66352126988635229, 1.3354806237146537, 0.89218650782008158, 2.0511319353734518, 2.8142480366395501, 5.4139872059777057]
network:
  value:
    transition_dim: 14
    horizon: 8
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    stride: 4
    include_actions: true
  diffusion:
    n_steps: 20
  discount: 0.997
  termination_penalty: -100
  return_horizon: 29
  reward: recorded
  target_mean: 85.524836960383823
  target_std: 13.8963600598147
trainer:
  steps: 67500
  batch: 32
  learning_rate: 0.00050000000000000001
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  grad_clip: 1
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
  precision: fp32
provenance:
  datasets:
    - /work/main/data/reproduce-hopper-medium/pte-exponential/round-01.bag
    - /work/main/data/reproduce-hopper-medium/pte-exponential/round-02.bag
    - /work/main/data/reproduce-hopper-medium/pte-exponential/round-03.bag
  steps: 67500
  seed: 0
  git_commit: aebd568
  train_seconds: 811.42738688600059
  written: 2026-12-22T15:04:36Z
weights_dtype: fp16
parameters: 584865
