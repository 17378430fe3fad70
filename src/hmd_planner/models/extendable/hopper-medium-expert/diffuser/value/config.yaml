format: hmd_model/1
kind: value
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.021181814515596323, 0.24298519079298428, 0.040195499593894055, 1.3016957796828947, -0.001621219577448261, -0.43595500658292069, -0.11892292031144515, 0.20299268932727846, 2.2454482761661683, -0.03430965017178042, -0.00095326188033027163, -0.17308710478258066, -0.062193264181608712, -0.2849953137845978]
  scale: [0.39758371901624057, 0.56150079997253244, 0.70070060931398404, 0.1500809740669547, 0.065946055568767092, 0.20506440870489245, 0.17134469275369729, 0.57095915712087508, 0.65835095225167772, 1.3666386708796265, 0.96074782044046947, 1.9311039562759116, 2.4650307759367789, 5.9735730109360139]
network:
  value:
    transition_dim: 14
    horizon: 8
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    stride: 1
    include_actions: true
  diffusion:
    n_steps: 20
  discount: 0.997
  termination_penalty: -100
  return_horizon: 0
  target_mean: 28.786873967285128
  target_std: 6.8712850350614438
trainer:
  steps: 59500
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
    - /work/main/data/reproduce-hopper-medium-expert/d0.bag
  steps: 59500
  seed: 0
  git_commit: 0106aa3
  train_seconds: 1531.2793924730006
  written: 2026-12-21T21:12:00Z
weights_dtype: fp16
parameters: 584865
