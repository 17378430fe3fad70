# Diffuser's value head for the segments Diffuser: discounted return-to-go (0.997, termination
# penalty -100) from a window's first step to the end of ITS SEGMENT (the parent episode is
# withheld in the extendable setting), on the diffusion model's 20-step schedule.
kind: value
out: data/models/hopper-medium-segments-diffuser/value
datasets: [data/hopper-medium-segments.bag]
normalizer: gaussian
network:
  value: {horizon: 8, base_dim: 32, dim_mults: [1, 2, 4]}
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
