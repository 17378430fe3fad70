# The tiny Diffuser's inverse-dynamics head, for the controller_node's idm controller.
kind: inverse_dynamics
out: src/hmd_planner/test/models/tiny-hopper-diffuser/inverse_dynamics
datasets: [data/hopper-expert-tiny.bag]
normalizer: gaussian
network:
  hidden: [128, 128]
trainer: {steps: 3000, batch: 256, learning_rate: 1.0e-3, ema_start: 200, log_every: 100, checkpoint_every: 3000, seed: 0, threads: 1}
