format: hmd_model/1
kind: depth
scene: maze2d-giant
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84023535251617432, 0.84019017219543457, -6.6585540771484375, -6.6688299179077148]
  scale: [1, 1, 4.6592356562614441, 6.6590293645858765, 6.6857337951660156, 6.6741824150085449]
network:
  mlp:
    input_dim: 4
    hidden: [256, 256]
    output_dim: 4
  level_spans: [22, 110, 330, 990]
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
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-01.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-02.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-03.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-04.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-05.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-06.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-07.bag
  steps: 4000
  seed: 0
  git_commit: d7484a0
  train_seconds: 5.8192971760000001
  written: 2026-12-24T17:46:57Z
weights_dtype: fp16
parameters: 68100
