format: hmd_model/1
kind: value
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.017437625060661321, 0.14997001497289661, 0.013138281236208547, 1.1714671680011035, -0.018605719483025304, -0.50594545479617314, -0.1821229296132677, 0.36879159430487496, 1.9347158050041335, -0.19643247098315972, 0.019735084835972267, -0.54079338794491494, -0.26465569098487113, -0.45663283677446981]
  scale: [0.39541241164135893, 0.55190243938848194, 0.69800059619672594, 0.1295919233915887, 0.055650439325402944, 0.28131997019271859, 0.21351940522809479, 0.44933574110554825, 0.87397052632240368, 1.064592317732294, 0.85117079576494714, 1.7528545147619752, 2.5275792176377632, 4.8236508383197494]
network:
  value:
    transition_dim: 14
    horizon: 8
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    stride: 4
    include_actions: true
  diffusion:
    n_steps: 20
  discount: 0.997
  termination_penalty: -100
  return_horizon: 29
  reward: recorded
  target_mean: 83.852607568442465
  target_std: 20.252798097526419
trainer:
  steps: 67500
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
    - /work/main/data/reproduce-hopper-medium-replay/pte-exponential/round-01.bag
    - /work/main/data/reproduce-hopper-medium-replay/pte-exponential/round-02.bag
    - /work/main/data/reproduce-hopper-medium-replay/pte-exponential/round-03.bag
  steps: 67500
  seed: 0
  git_commit: 9886617
  train_seconds: 1052.2899095430005
  written: 2026-12-23T22:54:45Z
weights_dtype: fp16
parameters: 584865
