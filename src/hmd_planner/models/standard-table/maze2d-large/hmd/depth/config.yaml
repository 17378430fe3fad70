format: hmd_model/1
kind: depth
scene: maze2d-large
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84109026193618774, 0.840861976146698, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 3.1590768992900848, 4.6590539515018463, 5.2262554168701172, 5.2262554168701172]
network:
  mlp:
    input_dim: 4
    hidden: [256, 256]
    output_dim: 3
  level_spans: [38, 190, 570]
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
    - /work/main/data/reproduce-maze2d-large-standard/d0.bag
  steps: 4000
  seed: 0
  git_commit: 40d8aca
  train_seconds: 6.2383028209999996
  written: 2026-12-24T01:24:56Z
weights_dtype: fp16
parameters: 67843
