# PTE settings of Franka Kitchen on 10-step segments of the scripted demonstrations:
#   make pte SCENE=kitchen PTE_CONFIG=src/hmd_pte/config/kitchen-pte.yaml BASE=... PTE_MODELS=...
# Exponential PTE (S = T = the previous round) as for locomotion: minimum lengths 20 / 40 / 80
# from 10-step segments, the rounds the seed uses; each round the size of the standard dataset
# (D4RL's pool, about 137k transitions). Rewards are labelled exactly from the stitched states
# (the number of the task set's subtasks satisfied), so no reward head is needed.
strategy: exponential
rounds: 3
transitions: 137000
stitch:
  # Reachability and steps over the robot and object positions (the goal part is fixed by the
  # task set) in units of D0's spread per dimension: joint angles, door angles and the kettle's
  # position differ in scale.
  normalize_reach: true
  delta: 0.5
  # The observation has positions only; one source state at dt 0.08 still says where the arm is.
  source_context: 1
  # A 10-state bridge: the source's last state, then at least 5 free states, then the target's
  # first k + 1 <= 4 states; the first pass must approach the target at index >= 3.
  max_prefix: 3
  min_bridge_index: 3
  # Point-mass smoothing is Maze2D's; the arm's bridge states come from the stitcher as sampled.
  smooth_iterations: 0
  sampler: ddim
  steps: 10
  batch: 256
