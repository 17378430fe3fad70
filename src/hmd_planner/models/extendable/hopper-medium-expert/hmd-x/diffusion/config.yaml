format: hmd_model/1
kind: diffusion
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.011347748869085697, 0.22146828477996833, 0.020481756553122173, 1.3113470940736116, -0.00087599475816103119, -0.4366542856225436, -0.11729465264714807, 0.2040272055547547, 2.2892205019004424, -0.0050389000615416197, 0.00067792109465885037, -0.12156807382639859, -0.015443410260534413, -0.27328992076213104]
  scale: [0.37071547262274646, 0.55068858957775058, 0.71024096570304007, 0.14873923597278088, 0.066488483956683983, 0.17878828755006265, 0.16944872492816385, 0.56725624745969261, 0.54755109552105741, 1.3822787643986481, 0.91808847797044779, 1.9037549902793682, 2.4404344081990157, 6.1001237742518564]
network:
  unet:
    transition_dim: 14
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 2
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 3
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
      datasets: [/work/main/data/reproduce-hopper-medium-expert/d0.bag]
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
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-01.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-02.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-03.bag
  steps: 79000
  seed: 0
  git_commit: 6e42737
  train_seconds: 1651.6056138060003
  written: 2026-12-22T13:59:51Z
weights_dtype: fp16
parameters: 1003886
