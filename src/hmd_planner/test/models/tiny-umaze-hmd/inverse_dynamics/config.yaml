format: hmd_model/1
kind: inverse_dynamics
scene: maze2d-umaze
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84203451871871948, 0.84145772457122803, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 1.1566168367862701, 1.1589964032173157, 5.2262554168701172, 5.2262554168701172]
network:
  mlp:
    input_dim: 8
    hidden: [32, 32]
    output_dim: 2
trainer:
  steps: 1500
  batch: 128
  learning_rate: 0.001
  ema_decay: 0.995
  ema_start: 200
  ema_every: 10
  grad_clip: 0
  log_every: 100
  checkpoint_every: 1500
  seed: 0
  threads: 1
provenance:
  datasets:
    - data/maze2d-umaze-standard.bag
  steps: 1500
  seed: 0
  git_commit: 01bfa95
  train_seconds: 0.75346753100000008
  written: 2026-12-14T21:33:22Z
