format: hmd_model/1
kind: inverse_dynamics
scene: maze2d-large
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84112411737442017, 0.84183388948440552, -6.7228317260742188, -6.7357597351074219]
  scale: [1, 1, 3.1590239703655243, 4.6584511697292328, 6.7339181900024414, 6.7362575531005859]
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
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-01.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-02.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-03.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-04.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-05.bag
  steps: 4000
  seed: 0
  git_commit: 78b97d6
  train_seconds: 6.0085018159999999
  written: 2026-12-24T02:23:04Z
weights_dtype: fp16
parameters: 68610
