format: hmd_planner/1
kind: hmd
scene: maze2d-xxlarge
diffusion: diffusion
depth: depth
inverse_dynamics: inverse_dynamics
strides: [1, 5, 15, 45]
top_intervals: 26
window: 28
sampler: ddim
steps: 10
eta: 1.0
escalate_infeasible: true
goal_intervals: [18, 22, 26]
candidates: 4
