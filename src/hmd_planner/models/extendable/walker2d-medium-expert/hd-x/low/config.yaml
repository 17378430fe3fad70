format: hmd_model/1
kind: diffusion
scene: walker2d
obs_dim: 17
action_dim: 6
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.33624308967588035, 0.36637333648108372, 0.51534879345238782, 0.31653213110579825, 0.19000969076293178, 0.096581752843480737, 1.233340925011646, 0.25122006276282072, -0.074423495816667171, -0.078661771801205357, 0.51546672366733048, -0.14199180666673775, -0.048091898207768442, 0.25581344425825503, 3.2640893450858757, 0.040965037937912924, -0.011595267081128015, 0.039859125364057356, 0.052753659871680215, 0.31779010204468938, -0.11269595471276382, 0.015105073435729534, -0.45989828113816489]
  scale: [0.54452175434840311, 0.47166654119313245, 0.56624116621505771, 0.55502672535124808, 0.55495603075897693, 0.75940458695535717, 0.06389008558454605, 0.12907877569174608, 0.14052436176312033, 0.15463868808784365, 0.4891893163994937, 0.19674975547916171, 0.12382077052470371, 0.5721614478659709, 0.7580604597562618, 0.70094646121919435, 1.5260026924570629, 2.272638435431924, 2.3611475900450749, 4.3552604726022857, 2.4127315515680308, 1.844157066024064, 6.3918176968874665]
network:
  unet:
    transition_dim: 17
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 0
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 0
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 0
      window:
        horizon: 8
        stride: 1
        include_actions: false
      conditions:
        - [0, 4]
trainer:
  steps: 42000
  batch: 32
  learning_rate: 0.00050000000000000001
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  grad_clip: 1
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
  precision: fp32
provenance:
  datasets:
    - /work/main/data/reproduce-walker2d-medium-expert/pte-exponential/round-01.bag
    - /work/main/data/reproduce-walker2d-medium-expert/pte-exponential/round-02.bag
  steps: 42000
  seed: 0
  git_commit: 537b2ab
  train_seconds: 1360.0670898529991
  written: 2026-12-23T16:09:22Z
weights_dtype: fp16
parameters: 1000049
