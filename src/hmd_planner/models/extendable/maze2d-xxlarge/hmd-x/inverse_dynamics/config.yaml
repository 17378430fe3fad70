format: hmd_model/1
kind: inverse_dynamics
scene: maze2d-xxlarge
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.841133713722229, 0.8417510986328125, -6.5855979919433594, -6.6260814666748047]
  scale: [1, 1, 7.6588179469108582, 10.658485412597656, 6.6302299499511719, 6.6340327262878418]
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
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-01.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-02.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-03.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-04.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-05.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-06.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-07.bag
  steps: 4000
  seed: 0
  git_commit: e800fdb
  train_seconds: 5.4344301490000015
  written: 2026-12-24T09:36:39Z
weights_dtype: fp16
parameters: 68610
