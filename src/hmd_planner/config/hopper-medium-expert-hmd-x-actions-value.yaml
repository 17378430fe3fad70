# The top level's value head for hopper-medium-expert-hmd-x-actions.yaml: its windows (8 states
# 4 steps apart) with their actions, the row's target (the return of the 29 steps a window spans,
# discount 0.997, -100 for a fall) and steps.
kind: value
out: data/models/hopper-medium-expert-hmd-x-actions/value
datasets: [data/reproduce-hopper-medium-expert/pte-exponential/round-01.bag, data/reproduce-hopper-medium-expert/pte-exponential/round-02.bag, data/reproduce-hopper-medium-expert/pte-exponential/round-03.bag]
normalizer: gaussian
network:
  value: {horizon: 8, stride: 4, include_actions: true, base_dim: 32, dim_mults: [1, 2, 4]}
  diffusion: {n_steps: 20}
  discount: 0.997
  termination_penalty: -100
  return_horizon: 29
trainer: {steps: 67500, batch: 32, learning_rate: 5.0e-4, ema_decay: 0.995, ema_start: 1000, ema_every: 10, grad_clip: 1.0, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
