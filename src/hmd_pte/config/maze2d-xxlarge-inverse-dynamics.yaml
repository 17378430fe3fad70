# Inverse dynamics (s_t, s_t+1) -> a_t on the base set D0 of maze2d-xxlarge: labels PTE bridges.
kind: inverse_dynamics
out: models/maze2d-xxlarge-pte/inverse_dynamics
datasets: [data/maze2d-xxlarge-base.bag]
normalizer: limits
network:
  hidden: [256, 256]
trainer: {steps: 4000, batch: 256, learning_rate: 1.0e-3, ema_start: 500, log_every: 200, checkpoint_every: 2000, seed: 0, threads: 1}
