format: hmd_model/1
kind: diffusion
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.045161248453243701, 0.19271886375817751, -0.0091541526211601984, 1.2230269533490796, -0.0067647218608836053, -0.42901670107418988, -0.18164092117708769, 0.24139190821798109, 2.011468744454787, 0.055184268988028327, 0.13610740222916087, -0.24261098278834611, -0.19795598658937322, -1.127991315771502]
  scale: [0.38541316218823363, 0.57606448951478517, 0.75096633696790416, 0.12548396034181955, 0.065096916873165142, 0.22706848952176731, 0.20649447904075949, 0.52146197166832242, 0.68411495456679006, 1.3183682430417023, 0.87421482182078769, 2.1021811310366507, 2.8759561659889554, 5.1841987835616772]
network:
  unet:
    transition_dim: 11
    base_dim: 32
    dim_mults: [1, 2, 4]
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
        horizon: 8
        stride: 1
        include_actions: false
      conditions:
        - [0, 4]
trainer:
  steps: 42000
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
  steps: 42000
  seed: 0
  git_commit: 61279bb
  train_seconds: 3221.4509612320003
  written: 2026-12-18T02:49:13Z
weights_dtype: fp16
parameters: 998699
