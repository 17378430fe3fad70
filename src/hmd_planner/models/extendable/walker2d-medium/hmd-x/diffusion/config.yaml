format: hmd_model/1
kind: diffusion
scene: walker2d
obs_dim: 17
action_dim: 6
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.19738495192464886, 0.25446383932237693, 0.69322403999385207, 0.55659451081565225, 0.22657562761926486, 0.012657021227804936, 1.2559212302146936, 0.29739177307136028, -0.060992408686363887, -0.083882566087861363, 0.69895236265100225, -0.054599485804353823, -0.066017184831775044, 0.21629278955339223, 2.6252690664360481, 0.06089984534261448, -0.029459127747565577, 0.073146222520074522, 0.12596787405107723, 0.0089275606696148455, -0.15557409488645099, -0.0043182091397035282, -0.76548397826562786]
  scale: [0.55283276707794604, 0.50844824950828282, 0.4036144421593329, 0.38099370782267672, 0.57000341626997908, 0.77860080866718329, 0.081363242754296058, 0.13448431150374768, 0.12042973140565415, 0.18973222731435879, 0.40369941451797786, 0.11117001472870267, 0.13164046320868752, 0.59389588671313109, 0.51259238590432965, 0.88227668009253002, 1.4385176098923476, 1.9231061826967608, 2.4844114752892503, 3.0397995605528894, 1.7415512247709202, 2.2680324820627749, 6.5339661961536617]
network:
  unet:
    transition_dim: 23
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 2
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 6
    action_weight: 10
  condition: start_goal
  level_batches: single
  levels:
    - level: 1
      window:
        horizon: 8
        stride: 1
        include_actions: true
      conditions:
        - [0]
        - [0, 4]
      datasets: [/work/main/data/reproduce-walker2d-medium/d0.bag]
    - level: 2
      window:
        horizon: 8
        stride: 4
        include_actions: true
      conditions:
        - [0]
trainer:
  steps: 79000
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
    - /work/main/data/reproduce-walker2d-medium/pte-exponential/round-01.bag
    - /work/main/data/reproduce-walker2d-medium/pte-exponential/round-02.bag
  steps: 79000
  seed: 0
  git_commit: b97016f
  train_seconds: 1472.0809878089992
  written: 2026-12-22T14:17:53Z
weights_dtype: fp16
parameters: 1005911
