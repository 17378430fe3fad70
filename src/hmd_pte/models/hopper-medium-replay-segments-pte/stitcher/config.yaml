format: hmd_model/1
kind: diffusion
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.021173459903142674, 0.1452384099085994, 0.048412303695506691, 1.1546312651966064, -0.017515183394550705, -0.48269635168677677, -0.20861276176062452, 0.31367535830266613, 1.8158573887844462, -0.28890263397237631, -0.018210247790680374, -0.62869296029571053, -0.34575935285485471, -0.28939726649306824]
  scale: [0.45880346059508381, 0.58731860311617179, 0.71376876543340373, 0.14292642105862835, 0.060268101377585453, 0.32521913943589453, 0.24068261766767318, 0.47157852290226332, 1.0525654796096626, 1.0051961660948197, 0.99991797533152571, 1.8196952925660816, 2.5929102755561564, 4.7117302952899216]
network:
  unet:
    transition_dim: 11
    base_dim: 32
    dim_mults: [1, 2]
    kernel_size: 5
    num_levels: 0
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 0
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 0
      window:
        horizon: 10
        stride: 1
        include_actions: false
      conditions:
        - [0]
        - [0, 9]
        - [0, 8, 9]
        - [0, 7, 8, 9]
        - [0, 6, 7, 8, 9]
trainer:
  steps: 20000
  batch: 64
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
    - /work/main/data/reproduce-hopper-medium-replay/d0.bag
  steps: 20000
  seed: 0
  git_commit: 9f61ca1
  train_seconds: 277.79839852099991
  written: 2026-12-23T21:44:36Z
weights_dtype: fp16
parameters: 249323
