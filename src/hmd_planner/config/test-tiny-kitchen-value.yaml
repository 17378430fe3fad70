# The tiny kitchen Diffuser's value head: discount 0.997 and no termination penalty (a kitchen
# episode ends when its subtasks are done, which is no failure), its 20-step schedule.
kind: value
out: src/hmd_planner/test/models/tiny-kitchen-diffuser/value
datasets: [data/kitchen-partial-segments-tiny.bag]
normalizer: gaussian
network:
  value: {horizon: 8, base_dim: 16, dim_mults: [1, 2]}
  diffusion: {n_steps: 20}
  discount: 0.997
  termination_penalty: 0
trainer: {steps: 2000, batch: 64, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
