# Inverse dynamics (s_t, s_t+1) -> a_t on hopper-medium's segments: the IDM controller's head.
kind: inverse_dynamics
out: data/models/hopper-medium-segments-diffuser/inverse_dynamics
datasets: [data/hopper-medium-segments.bag]
normalizer: gaussian
network:
  hidden: [256, 256]
trainer: {steps: 20000, batch: 256, learning_rate: 1.0e-3, ema_start: 500, log_every: 500, checkpoint_every: 5000, seed: 0, threads: 1}
