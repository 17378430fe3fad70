# The tiny Diffuser's value head (discount 0.997, termination penalty -100, its 20-step schedule).
kind: value
out: src/hmd_planner/test/models/tiny-hopper-diffuser/value
datasets: [data/hopper-expert-tiny.bag]
normalizer: gaussian
network:
  value: {horizon: 8, base_dim: 16, dim_mults: [1, 2]}
  diffusion: {n_steps: 20}
  discount: 0.997
  termination_penalty: -100
trainer: {steps: 2000, batch: 64, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
