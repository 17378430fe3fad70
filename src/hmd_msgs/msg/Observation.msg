# What the simulator publishes after every physics step (and after reset / set_state).
Header header             # stamp = simulation time (monotonic across resets), frame_id = "world"
float32[] state           # observation vector (Maze2D: x, y, vx, vy; Hopper 11, Walker2d 17)
float32 reward            # reward of the step that produced this observation (0 after reset)
bool terminated           # the task ended the episode (Hopper fell); never for Maze2D
bool truncated            # the episode reached its step limit (get_info's episode_steps)
bool done                 # terminated or truncated: the simulator refuses actions until a reset
uint64 step               # step index within the current episode (0 right after reset)
uint64 episode            # number of resets so far
string[] info_keys        # named per-step values beside the reward (Kitchen: each subtask
                          # satisfied now, done_<subtask> for those rewarded this episode)
float64[] info_values     # one per info_keys entry
