format: hmd_model/1
kind: value
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.011347748869085697, 0.22146828477996833, 0.020481756553122173, 1.3113470940736116, -0.00087599475816103119, -0.4366542856225436, -0.11729465264714807, 0.2040272055547547, 2.2892205019004424, -0.0050389000615416197, 0.00067792109465885037, -0.12156807382639859, -0.015443410260534413, -0.27328992076213104]
  scale: [0.37071547262274646, 0.55068858957775058, 0.71024096570304007, 0.14873923597278088, 0.066488483956683983, 0.17878828755006265, 0.16944872492816385, 0.56725624745969261, 0.54755109552105741, 1.3822787643986481, 0.91808847797044779, 1.9037549902793682, 2.4404344081990157, 6.1001237742518564]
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
  target_mean: 92.007554087714112
  target_std: 11.487990347511724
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
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-01.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-02.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-03.bag
  steps: 67500
  seed: 0
  git_commit: 1b97a7d
  train_seconds: 755.84988847400007
  written: 2026-12-22T14:12:33Z
weights_dtype: fp16
parameters: 584865
