format: hmd_model/1
kind: value
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.011237188904159239, 0.22062858850735179, 0.019895679355873188, 1.3114030477795009, -0.00073229573160958714, -0.43652343064822807, -0.11729797178363689, 0.20334429901460951, 2.2896609269788879, -0.0023968332116736518, 0.0026316738203324558, -0.12144267524329593, -0.012480168846921469, -0.27381303308243565]
  scale: [0.37089486152314471, 0.55082430829645934, 0.71004184462998421, 0.14831989621428981, 0.066514806085137074, 0.17798452948525717, 0.16933008170597638, 0.56678854699724757, 0.54453395698662632, 1.3829097796926375, 0.9190988104004163, 1.906709372834269, 2.447601005632511, 6.1086418992857245]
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
  reward: recorded
  target_mean: 101.08512375955061
  target_std: 12.230232699938012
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
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-01.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-02.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-03.bag
  steps: 35500
  seed: 0
  git_commit: 88cbaa3
  train_seconds: 1383.8489950029998
  written: 2026-12-22T00:28:21Z
weights_dtype: fp16
parameters: 584865
