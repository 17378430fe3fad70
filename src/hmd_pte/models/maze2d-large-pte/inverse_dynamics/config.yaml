format: hmd_model/1
kind: inverse_dynamics
scene: maze2d-large
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84086745977401733, 0.84183388948440552, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 3.1591522991657257, 4.6584511697292328, 5.2262554168701172, 5.2262554168701172]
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
provenance:
  datasets:
    - data/maze2d-large-base.bag
  steps: 4000
  seed: 0
  git_commit: 156085e
  train_seconds: 199.41622405500004
  written: 2026-12-14T23:21:58Z
