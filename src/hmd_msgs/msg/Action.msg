# A command for the simulator; its length must equal the scene's action_dim and values must be
# finite. The simulator clips each value to the actuator range ([-1, 1] for Maze2D).
Header header
float32[] data
