# What the simulator publishes after every physics step (and after reset / set_state).
Header header             # stamp = simulation time (monotonic across resets), frame_id = "world"
float32[] state           # observation vector (Maze2D: x, y, vx, vy)
float32 reward            # reward of the step that produced this observation (0 after reset)
bool done                 # true when the episode reached its step limit
uint64 step               # step index within the current episode (0 right after reset)
uint64 episode            # number of resets so far
