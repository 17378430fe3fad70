format: hmd_model/1
kind: inverse_dynamics
scene: maze2d-giant
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84023535251617432, 0.84019017219543457, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 4.6592680811882019, 6.6596888303756714, 5.2262554168701172, 5.2262554168701172]
network:
  mlp:
    input_dim: 8
    hidden: [256, 256]
    output_dim: 2
trainer:
  steps: 4000
  batch: 256
  learning_rate: 0.001
  ema_decay: 0.995
  ema_start: 500
  ema_every: 10
  grad_clip: 0
  log_every: 200
  checkpoint_every: 2000
  seed: 0
  threads: 1
  precision: fp32
provenance:
  datasets:
    - /work/main/data/reproduce-maze2d-giant/d0.bag
  steps: 4000
  seed: 0
  git_commit: 059501a
  train_seconds: 5.7431024850000005
  written: 2026-12-24T14:22:19Z
weights_dtype: fp16
parameters: 68610
