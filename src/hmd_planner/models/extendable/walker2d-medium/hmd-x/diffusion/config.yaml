format: hmd_model/1
kind: diffusion
scene: walker2d
obs_dim: 17
action_dim: 6
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.19830700730916573, 0.25551758696946808, 0.69258000482732951, 0.55608802233077881, 0.22677047464391736, 0.016785985672210551, 1.2559202669341047, 0.29739007231934245, -0.06099150515671365, -0.083884367368246532, 0.69894101901687433, -0.054601924217487711, -0.066016423380013428, 0.21630279569022881, 2.6252630553289045, 0.060895557331335545, -0.029443986867838799, 0.073168747735060477, 0.12602976441812536, 0.00094530622613115344, -0.15555689129049016, -0.00422727570438222, -0.78655155184114112]
  scale: [0.55067886504987773, 0.50783712987659346, 0.40422017560031781, 0.37953154913484083, 0.56984177963034621, 0.77798809732724883, 0.081363107857247041, 0.1344852009245025, 0.12042889274430588, 0.18973231010128508, 0.40371589042984163, 0.11117354722013623, 0.13164022049187299, 0.5938884754596836, 0.51258672834042351, 0.8822670480859458, 1.4385089526892063, 1.9230927295521101, 2.484131137045563, 3.0038103204723181, 1.7415491201846214, 2.2678542549949445, 6.4373626734863922]
network:
  unet:
    transition_dim: 17
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 2
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 0
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 1
      window:
        horizon: 8
        stride: 1
        include_actions: false
      conditions:
        - [0]
        - [0, 4]
    - level: 2
      window:
        horizon: 8
        stride: 4
        include_actions: false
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
  git_commit: 2bde890
  train_seconds: 4148.2268035029983
  written: 2026-12-21T06:56:41Z
weights_dtype: fp16
parameters: 1004561
