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
  # task set) in their own units (radians, metres), not in units of D0's spread as locomotion
  # does: the objects a demonstration leaves alone (the hinge cabinet always, the others in
  # about a third of them) vary in D0 only by the observation noise, so dividing by their spread
  # would make the noise dominate the distance (about sqrt(2 x 30) spread units between two
  # states that agree on everything else). 0.3 in joint radians and metres: on kitchen-partial's
  # segments 9-32% of the stitches tried per round found no target within it, and the kept
  # ones' mean gap was 0.21 (docs/kitchen.md).
  normalize_reach: false
  delta: 0.3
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
