format: hmd_planner/1
kind: hmd
scene: maze2d-large
diffusion: diffusion
depth: depth
inverse_dynamics: inverse_dynamics
strides: [1, 5, 15]
top_intervals: 38
window: 40
sampler: ddim
steps: 10
eta: 1.0
escalate_infeasible: true
goal_intervals: [26, 32, 38]
candidates: 4
