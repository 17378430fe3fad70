format: hmd_planner/1
kind: hmd
scene: maze2d-giant
diffusion: diffusion
depth: depth
inverse_dynamics: inverse_dynamics
strides: [1, 5, 15, 45]
top_intervals: 22
window: 24
sampler: ddim
steps: 10
eta: 1.0
escalate_infeasible: true
goal_intervals: [15, 18, 22]
candidates: 4
