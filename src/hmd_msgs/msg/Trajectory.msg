# One whole trajectory of a dataset (one bag message per trajectory, never per transition).
# Arrays are flattened row-major: element (t, d) of observations is observations[t * obs_dim + d].
# Bags written before December 2026 hold hmd_msgs/TrajectoryV1 (no terminal flags, no states);
# the dataset reader accepts both.

uint8 SOURCE_BASE = 0      # short independent trajectory (the paper's extendable D0)
uint8 SOURCE_STANDARD = 1  # segment of a D4RL-style continuous stream, cut at goal arrivals
uint8 SOURCE_PTE = 2       # stitched by Progressive Trajectory Extension (round > 0)
uint8 SOURCE_EPISODE = 3   # one whole episode of a policy (locomotion datasets)
uint8 SOURCE_SEGMENT = 4   # a fixed-length piece of an episode (the extendable split)

string scene              # scene name, e.g. "maze2d-large", "hopper"
uint64 id                 # unique within its dataset; parent_ids refer to these
uint32 length             # T: number of time steps
uint32 obs_dim            # D_o: observation size (Maze2D 4: x, y, vx, vy; Hopper 11; Walker2d 17)
uint32 action_dim         # D_a: action size (Maze2D 2, Hopper 3, Walker2d 6)
float32[] observations    # T x D_o, observation before the action at each step
float32[] actions         # T x D_a, action applied at each step
float32[] rewards         # T, reward received for each step
float32[] goal            # goal the trajectory was driven towards (Maze2D: x, y; empty if none)
uint8 source              # one of SOURCE_*
uint32 round              # PTE round that produced it (0 for base and standard data)
uint64[] parent_ids       # PTE: ids of the source and target trajectories it was stitched from
uint64 seed               # seed of the collector or PTE run that produced it
# How the episode ended at the last step (D4RL's terminals and timeouts). done = either.
bool terminated           # the task's own end after the last action (Hopper fell)
bool truncated            # the time limit after the last action (1000 steps for locomotion)
uint32 state_dim          # D_s: size of states; 0 when the observation is the full state (Maze2D)
float32[] states          # T x D_s, full simulator state before each step (locomotion: qpos with
                          # x, unclipped qvel), so any transition can be replayed exactly
uint64 episode_id         # SOURCE_SEGMENT: id of the episode it was cut from (0 otherwise)
uint32 episode_offset     # SOURCE_SEGMENT: index of its first step within that episode
