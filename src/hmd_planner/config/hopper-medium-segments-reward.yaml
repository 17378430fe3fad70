# Reward head r(s_t, a_t) on hopper-medium's segments: labels the rewards of PTE's bridges.
# Held-out error: hmd_head_error on hopper-medium transitions from another collection seed.
kind: reward
out: data/models/hopper-medium-segments-diffuser/reward
datasets: [data/hopper-medium-segments.bag]
normalizer: gaussian
network:
  hidden: [256, 256]
trainer: {steps: 20000, batch: 256, learning_rate: 1.0e-3, ema_start: 500, log_every: 500, checkpoint_every: 5000, seed: 0, threads: 1}
