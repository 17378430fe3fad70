format: hmd_model/1
kind: inverse_dynamics
scene: maze2d-xxlarge
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.841133713722229, 0.8417510986328125, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 7.6588179469108582, 10.658485412597656, 5.2262554168701172, 5.2262554168701172]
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
    - data/maze2d-xxlarge-base.bag
  steps: 4000
  seed: 0
  git_commit: 1ad3d92
  train_seconds: 87.492414588000003
  written: 2026-12-15T02:17:24Z
