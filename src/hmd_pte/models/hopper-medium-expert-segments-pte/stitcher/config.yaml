format: hmd_model/1
kind: diffusion
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.021181814515596323, 0.24298519079298428, 0.040195499593894055, 1.3016957796828947, -0.001621219577448261, -0.43595500658292069, -0.11892292031144515, 0.20299268932727846, 2.2454482761661683, -0.03430965017178042, -0.00095326188033027163, -0.17308710478258066, -0.062193264181608712, -0.2849953137845978]
  scale: [0.39758371901624057, 0.56150079997253244, 0.70070060931398404, 0.1500809740669547, 0.065946055568767092, 0.20506440870489245, 0.17134469275369729, 0.57095915712087508, 0.65835095225167772, 1.3666386708796265, 0.96074782044046947, 1.9311039562759116, 2.4650307759367789, 5.9735730109360139]
network:
  unet:
    transition_dim: 11
    base_dim: 32
    dim_mults: [1, 2]
    kernel_size: 5
    num_levels: 0
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 0
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 0
      window:
        horizon: 10
        stride: 1
        include_actions: false
      conditions:
        - [0]
        - [0, 9]
        - [0, 8, 9]
        - [0, 7, 8, 9]
        - [0, 6, 7, 8, 9]
trainer:
  steps: 20000
  batch: 64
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
  steps: 20000
  seed: 0
  git_commit: 5b7ebfe
  train_seconds: 1504.6552812429998
  written: 2026-12-21T02:36:09Z
weights_dtype: fp16
parameters: 249323
