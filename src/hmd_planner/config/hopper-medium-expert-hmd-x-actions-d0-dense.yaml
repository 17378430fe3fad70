# HM-Diffuser-X planning actions, with data per level: the dense level (j = 1) learns its states
# and actions from D0, the dataset's 10-step segments, where Diffuser (D0) plans actions worth 56.8;
# the jumpy level (j = 4) learns from the PTE rounds, which alone hold windows spanning 29 steps.
# Otherwise hopper-medium-expert-hmd-x-actions.yaml (the row's budget, 79,000 steps); its value head
# (hopper-medium-expert-hmd-x-actions-value.yaml) scores the jumpy level. The rounds' Gaussian
# normaliser serves both levels. Reads what `ROW=data scripts/reproduce hopper-medium-expert`
# regenerates (docs/locomotion-planning.md, "Data per level").
kind: diffusion
out: data/models/hopper-medium-expert-hmd-x-actions-d0-dense/diffusion
datasets: [data/reproduce-hopper-medium-expert/pte-exponential/round-01.bag, data/reproduce-hopper-medium-expert/pte-exponential/round-02.bag, data/reproduce-hopper-medium-expert/pte-exponential/round-03.bag]
normalizer: gaussian
network:
  unet: {base_dim: 32, dim_mults: [1, 2, 4], kernel_size: 5, num_levels: 2}
  diffusion: {n_steps: 20, predict_epsilon: false, clip_denoised: false, action_weight: 10}
  levels:
    - level: 1
      window: {horizon: 8, stride: 1, include_actions: true}
      conditions: [[0], [0, 4]]
      datasets: [data/reproduce-hopper-medium-expert/d0.bag]
    - level: 2
      window: {horizon: 8, stride: 4, include_actions: true}
      conditions: [[0]]
trainer: {steps: 79000, batch: 32, learning_rate: 5.0e-4, ema_decay: 0.995, ema_start: 1000, ema_every: 10, grad_clip: 1.0, log_every: 100, checkpoint_every: 2000, seed: 0, threads: 1}
