format: hmd_planner/1
kind: diffuser
scene: maze2d-giant
diffusion: diffusion
sampler: ddim
steps: 10
eta: 1.0
candidates: 12
