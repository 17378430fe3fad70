format: hmd_model/1
kind: diffusion
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.0027323604800694738, 0.23880941807981582, 0.0095367953682420192, 1.3482915829837323, 0.00046297872449035823, -0.38024660098790342, -0.097370071548939785, 0.1980220271098421, 2.2704829593055789, 0.032753149872794526, 0.0048556709276667788, -0.044171147493649185, -0.014296818303391677, -0.10668059326568419]
  scale: [0.3849227655086, 0.54266356443122299, 0.67468381263889909, 0.15006944927217031, 0.068337841643849304, 0.13381099398237997, 0.14903796041456885, 0.58322070935956383, 0.51937782548831557, 1.4234169389305806, 0.95648242117328897, 1.8152737243995676, 2.1648764648207912, 6.1095530000277529]
network:
  unet:
    transition_dim: 14
    base_dim: 16
    dim_mults: [1, 2]
    kernel_size: 5
    num_levels: 0
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 3
    action_weight: 10
  condition: start
  level_batches: single
  levels:
    - level: 0
      window:
        horizon: 8
        stride: 1
        include_actions: true
      conditions:
        []
trainer:
  steps: 2000
  batch: 64
  learning_rate: 0.001
  ema_decay: 0.995
  ema_start: 200
  ema_every: 10
  grad_clip: 0
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
  precision: fp32
provenance:
  datasets:
    - data/hopper-expert-tiny.bag
  steps: 2000
  seed: 0
  git_commit: 237eefc
  train_seconds: 84.156844951000011
  written: 2026-12-17T07:32:30Z
