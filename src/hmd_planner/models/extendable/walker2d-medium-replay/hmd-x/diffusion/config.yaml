format: hmd_model/1
kind: diffusion
scene: walker2d
obs_dim: 17
action_dim: 6
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.15670000060309322, 0.42037790573574946, 0.71673883777645675, 0.55865323191607363, 0.12888498078166616, -0.071393175386514379, 1.2013640600329005, 0.25639044841981495, -0.13835604892364156, -0.0085454136748384386, 0.80656459612182452, -0.0095263948507667666, -0.17185723118610075, 0.35945297193469566, 1.6431956840142563, 0.14087066028035361, 0.30422658185452733, 0.2725909854031543, 0.049453154140900325, -0.05589686732285231, -0.15596954916858086, 0.087795346066017535, -1.6962556934534558]
  scale: [0.55200255387648522, 0.47987892060599685, 0.3651292043193935, 0.41651230427177799, 0.54053277786389131, 0.71605346116855784, 0.085024319974900314, 0.24334169658573912, 0.20566519410374956, 0.064201963628668493, 0.067624220770954729, 0.069275288565350854, 0.27014048926896128, 0.53426963741084477, 0.89513753227511794, 0.7422273354585549, 1.4550105326529934, 1.9442615212461745, 1.5980952004829043, 1.4298125031826485, 1.4018145365669077, 2.0704001512036285, 5.0032377170557814]
network:
  unet:
    transition_dim: 23
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 2
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 6
    action_weight: 10
  condition: start_goal
  level_batches: single
  levels:
    - level: 1
      window:
        horizon: 8
        stride: 1
        include_actions: true
      conditions:
        - [0]
        - [0, 4]
      datasets: [/work/main/data/reproduce-walker2d-medium-replay/d0.bag]
    - level: 2
      window:
        horizon: 8
        stride: 4
        include_actions: true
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
    - /work/main/data/reproduce-walker2d-medium-replay/pte-exponential/round-01.bag
    - /work/main/data/reproduce-walker2d-medium-replay/pte-exponential/round-02.bag
  steps: 79000
  seed: 0
  git_commit: c3d9b2a
  train_seconds: 1707.9102396460005
  written: 2026-12-24T01:59:09Z
weights_dtype: fp16
parameters: 1005911
