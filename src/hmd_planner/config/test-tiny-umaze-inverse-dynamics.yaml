kind: inverse_dynamics
out: src/hmd_planner/test/models/tiny-umaze-hmd/inverse_dynamics
datasets: [data/maze2d-umaze-standard.bag]
network: {hidden: [32, 32]}
trainer: {steps: 1500, batch: 128, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 1500, seed: 0, threads: 1}
