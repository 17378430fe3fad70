format: hmd_model/1
kind: diffusion
scene: walker2d
obs_dim: 17
action_dim: 6
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.35225556017794013, 0.38358469246025195, 0.83383580834412241, 0.60169748192523898, 0.12771740074875021, -0.24951730039653269, 1.2217905023364211, 0.29752155074516773, -0.048612759658050661, -0.047804269181571109, 0.79131201131897233, -0.051948891279249648, -0.12154137333376318, 0.10220999647678183, 2.6078447155196471, 0.2517790131865435, 0.40899446438848197, 0.47701397213860058, 0.10563415894427323, -0.12628441946725114, -0.36662073317719357, -0.035864762164806198, -1.5966952128057228]
  scale: [0.55173854570537495, 0.54553009274288822, 0.31405316011056378, 0.35269588000873964, 0.56811776468876662, 0.7111137212786931, 0.074576491670715006, 0.13169366211565606, 0.11822019661670133, 0.1625922748768574, 0.18215219444436093, 0.10479324951647304, 0.15664306702135797, 0.53879374509409228, 0.59381368447967642, 0.77801324975248332, 1.3114133828438728, 1.6018024947931901, 1.9047104190377733, 1.6716549308254782, 1.5259499113900152, 2.594587226981576, 6.6012390530301648]
network:
  unet:
    transition_dim: 17
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 2
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 0
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 1
      window:
        horizon: 8
        stride: 1
        include_actions: false
      conditions:
        - [0]
        - [0, 4]
    - level: 2
      window:
        horizon: 8
        stride: 4
        include_actions: false
      conditions:
        - [0]
trainer:
  steps: 79000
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
    - /work/main/data/reproduce-walker2d-medium/pte-exponential/round-01.bag
    - /work/main/data/reproduce-walker2d-medium/pte-exponential/round-02.bag
  steps: 79000
  seed: 0
  git_commit: d93780a
  train_seconds: 7062.0550204780002
  written: 2026-12-20T19:27:05Z
weights_dtype: fp16
parameters: 1004561
