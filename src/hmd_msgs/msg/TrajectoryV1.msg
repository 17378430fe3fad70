# The hmd_msgs/Trajectory definition of bags written before December 2026 (same fields, same MD5
# sum 41a014410d85b9d1d89207b8c6562544). Kept only so that readers accept those bags: new bags use
# hmd_msgs/Trajectory. Do not change it.
# One whole trajectory of a dataset (one bag message per trajectory, never per transition).
# Arrays are flattened row-major: element (t, d) of observations is observations[t * obs_dim + d].

uint8 SOURCE_BASE = 0      # short independent trajectory (the paper's extendable D0)
uint8 SOURCE_STANDARD = 1  # segment of a D4RL-style continuous stream, cut at goal arrivals
uint8 SOURCE_PTE = 2       # stitched by Progressive Trajectory Extension (round > 0)

string scene              # scene name, e.g. "maze2d-large"
uint64 id                 # unique within its dataset; parent_ids refer to these
uint32 length             # T: number of time steps
uint32 obs_dim            # D_o: observation size (4 for Maze2D: x, y, vx, vy)
uint32 action_dim         # D_a: action size (2 for Maze2D)
float32[] observations    # T x D_o, observation before the action at each step
float32[] actions         # T x D_a, action applied at each step
float32[] rewards         # T, reward received for each step
float32[] goal            # goal the trajectory was driven towards (Maze2D: x, y)
uint8 source              # one of SOURCE_*
uint32 round              # PTE round that produced it (0 for base and standard data)
uint64[] parent_ids       # PTE: ids of the source and target trajectories it was stitched from
uint64 seed               # seed of the collector or PTE run that produced it
