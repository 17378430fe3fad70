# PTE settings of the locomotion family (hopper, walker2d) on 10-step segments:
#   make pte SCENE=hopper PTE_CONFIG=src/hmd_pte/config/locomotion-pte.yaml BASE=... PTE_MODELS=...
# Exponential PTE (S = T = the previous round): a stitch joins two trajectories of the previous
# round through a bridge, so the minimum length doubles each round, 20 / 40 / 80 from 10-step
# segments as in the seed; Linear PTE would add one segment per round and need 7 rounds to pass
# 80. Each round is the size of the standard dataset (1M transitions).
strategy: exponential
rounds: 3
transitions: 1000000
stitch:
  # Reachability and steps in units of D0's spread per observation dimension: joint angles and
  # velocities differ in scale by orders of magnitude.
  normalize_reach: true
  delta: 0.5
  # Velocities are in the observation, so the source's last state carries its motion.
  source_context: 1
  # A 10-state bridge: the source's last state, then at least 5 free states, then the target's
  # first k + 1 <= 4 states; the first pass must approach the target at index >= 3.
  max_prefix: 3
  min_bridge_index: 3
  # The positions-and-velocities consistency smoothing enforces is Maze2D's point mass; a
  # hopper's bridge states come from the stitcher as sampled (walker2d-pte.yaml clips them).
  smooth_iterations: 0
  sampler: ddim
  steps: 10
  batch: 256
