format: hmd_planner/1
kind: hd
scene: walker2d
high: high
low: low
value: value
inverse_dynamics: inverse_dynamics
jump: 4
top_intervals: 7
guide: {scale: 0.1, n_guide_steps: 2, t_stopgrad: 2, scale_grad_by_std: true}
sampler: ddim
steps: 5
candidates: 16
