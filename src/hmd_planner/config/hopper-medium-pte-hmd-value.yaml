# The value head of HM-Diffuser-X's top level on hopper-medium: 8 observations 4 steps apart (no
# actions), regressed onto Diffuser's discounted return-to-go (0.997, termination penalty -100)
# from the window's first step to the end of the PTE trajectory it was cut from (the parent
# episodes stay withheld), on the diffusion model's 20-step schedule. Windows span 29 steps, so
# rounds 2 and 3 (>= 40 steps) hold them; round 1 (20-28 steps) does not.
kind: value
out: data/models/hopper-medium-pte-hmd/value
datasets:
  - data/hopper-medium-segments-pte-exponential/round-02.bag
  - data/hopper-medium-segments-pte-exponential/round-03.bag
normalizer: gaussian
network:
  value: {horizon: 8, stride: 4, include_actions: false, base_dim: 32, dim_mults: [1, 2, 4]}
  diffusion: {n_steps: 20}
  discount: 0.997
  termination_penalty: -100
trainer:
  steps: 200000
  batch: 32
  learning_rate: 5.0e-4
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
