format: hmd_planner/1
kind: hmd
scene: walker2d
diffusion: diffusion
value: value
strides: [1, 4]
top_intervals: 7
window: 8
guide: {scale: 0.1, n_guide_steps: 2, t_stopgrad: 2, scale_grad_by_std: true}
sampler: ddim
steps: 5
candidates: 16
