format: hmd_model/1
kind: inverse_dynamics
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.011066314127676533, 0.22049859854780607, 0.023289840040638596, 1.3107989527012687, -0.00083904426747229968, -0.43763543614782474, -0.11699932821094422, 0.20515496429867142, 2.2905221611522579, -0.0050131693385986878, 0.00078012363282321242, -0.12342733280066155, -0.016375047109201384, -0.29393346885276911]
  scale: [0.36994255352967409, 0.5498843376787651, 0.72981341754757834, 0.14870543531727537, 0.0664635852695004, 0.17886758434824557, 0.16913588731152465, 0.56722261908963545, 0.54625751714455262, 1.3822701249881697, 0.91718310247283974, 1.9028276036045233, 2.4427241473672057, 6.0704054932488454]
network:
  mlp:
    input_dim: 22
    hidden: [256, 256]
    output_dim: 3
trainer:
  steps: 20000
  batch: 256
  learning_rate: 0.001
  ema_decay: 0.995
  ema_start: 500
  ema_every: 10
  grad_clip: 0
  log_every: 500
  checkpoint_every: 5000
  seed: 0
  threads: 1
  precision: fp32
provenance:
  datasets:
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-01.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-02.bag
    - /work/main/data/reproduce-hopper-medium-expert/pte-exponential/round-03.bag
  steps: 20000
  seed: 0
  git_commit: 6550b51
  train_seconds: 51.662179832000007
  written: 2026-12-21T16:35:43Z
weights_dtype: fp16
parameters: 72451
