kind: depth
out: src/hmd_planner/test/models/tiny-umaze-hmd/depth
datasets: [data/maze2d-umaze-standard.bag]
network: {level_spans: [6, 12, 24], hidden: [32, 32]}
trainer: {steps: 1500, batch: 128, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 1500, seed: 0, threads: 1}
