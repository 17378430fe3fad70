format: hmd_model/1
kind: value
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.044340485990074889, 0.19483258076687915, -0.0092643579064649682, 1.2234085972728279, -0.0066868205896363445, -0.4301217058632697, -0.18066814708253631, 0.24128156061184786, 2.0151191996946367, 0.054006290619330787, 0.13670639449876157, -0.23933631959822002, -0.19742579972801266, -1.1323960811464366]
  scale: [0.38522928506530046, 0.57719294751473804, 0.75105343389373003, 0.12567574263509873, 0.064999054466995915, 0.22651725462296499, 0.20645131952485188, 0.52160794891595008, 0.68192117610691472, 1.320023831041899, 0.87520613281726189, 2.1012360720791206, 2.8746665914754095, 5.1889686943697777]
network:
  value:
    transition_dim: 14
    horizon: 32
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    stride: 1
    include_actions: true
  diffusion:
    n_steps: 20
  discount: 0.997
  termination_penalty: -100
  return_horizon: 32
  target_mean: 90.240482402426295
  target_std: 15.100394575828458
trainer:
  steps: 35500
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
  steps: 35500
  seed: 0
  git_commit: 1a77b0f
  train_seconds: 817.95123007500035
  written: 2026-12-18T18:00:27Z
weights_dtype: fp16
parameters: 584865
