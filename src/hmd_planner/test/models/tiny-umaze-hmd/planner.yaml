format: hmd_planner/1
kind: hmd
scene: maze2d-umaze
diffusion: diffusion
depth: depth
inverse_dynamics: inverse_dynamics
strides: [1, 2, 4]
top_intervals: 6
window: 8
sampler: ddim
steps: 5
