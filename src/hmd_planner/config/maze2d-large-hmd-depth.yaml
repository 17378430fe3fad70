# Adaptive Plan Pondering for maze2d-large-hmd: (start, goal) -> the lowest level whose top plan
# spans the steps between them (26 intervals x strides 1, 5, 15).
kind: depth
out: models/maze2d-large-hmd/depth
datasets: [data/maze2d-large-standard.bag]
normalizer: limits
network:
  level_spans: [26, 130, 390]
  hidden: [256, 256]
trainer: {steps: 4000, batch: 256, learning_rate: 1.0e-3, ema_start: 500, log_every: 200, checkpoint_every: 2000, seed: 0, threads: 1}
