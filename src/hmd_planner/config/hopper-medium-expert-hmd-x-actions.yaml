# HM-Diffuser-X planning actions beside states at both levels (hopper-medium-expert's table row
# plans states only and acts through inverse dynamics, which caps it and Diffuser (D0) alike near
# 30: docs/locomotion-planning.md). The row's recipe otherwise: levels j = (1, 4), 8-state
# windows, 79,000 steps, Diffuser's action weight on the first action. Reads the rounds that
# `ROW=data scripts/reproduce hopper-medium-expert` regenerates.
kind: diffusion
out: data/models/hopper-medium-expert-hmd-x-actions/diffusion
datasets: [data/reproduce-hopper-medium-expert/pte-exponential/round-01.bag, data/reproduce-hopper-medium-expert/pte-exponential/round-02.bag, data/reproduce-hopper-medium-expert/pte-exponential/round-03.bag]
normalizer: gaussian
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 2}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false, action_weight: 10}
  levels:
    - level: 1
      window: {horizon: 8, stride: 1, include_actions: true}
      conditions: [[0], [0, 4]]
    - level: 2
      window: {horizon: 8, stride: 4, include_actions: true}
      conditions: [[0]]
trainer: {steps: 79000, batch: 32, learning_rate: 5.0e-4, ema_decay: 0.995, ema_start: 1000, ema_every: 10, grad_clip: 1.0, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
