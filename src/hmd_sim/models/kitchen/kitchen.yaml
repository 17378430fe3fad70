# Kitchen scene: D4RL's kitchen-{complete,partial,mixed}-v0 conventions (docs/kitchen.md).
name: kitchen
model: kitchen.xml                # MJCF beside this file
frame_skip: 40                    # dt = 0.002 s x 40 = 0.08 s
episode_steps: 280                # max_episode_steps of all three D4RL kitchen tasks
robot_dofs: 9                     # qpos[0:9]: 7 arm joints + 2 fingers; qpos[9:30]: objects
# Start pose (D4RL kitchen_multitask_v0 init_qpos): robot, then the objects (the kettle on the
# bottom-left burner, its quaternion w x y z); velocities start at zero.
init_qpos: [0.1484, -1.7685, 1.8439, -2.4769, 0.2603, 0.7125, 1.5952, 0.0479, 0.0371,
            0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            -0.2694, 0.3504, 1.6194, 1.0062, 0.0041, -0.0066, -0.0003]
# Action a in [-1, 1]^9 -> joint velocity v = clip(a * action_scale, +-velocity_limit); position
# target = observed robot qpos + v * dt, clipped to position_bounds (franka_config.xml).
action_scale: 2.0
velocity_limit: 10.0
position_bounds: [[-2.9, 2.9], [-1.8, 1.8], [-2.9, 2.9], [-3.1, 0.0], [-2.9, 2.9], [0.0, 3.8],
                  [-2.9, 2.9], [0.0, 0.04], [0.0, 0.04]]
# Observation noise, uniform +-amplitude per coordinate (robot_noise_ratio 0.1 x pos_noise_amp):
# robot joints 0.1 x 0.1; objects 0.1 x (0.005 knobs, burners, switch, light, slide; 0.1 hinge
# doors and microwave; 0.0005 kettle position; 0.1 kettle orientation). Rewards read the noisy
# object positions, as D4RL's do. `observation_noise: false` gives the exact state.
observation_noise: true
robot_noise: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]
object_noise: [0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005, 0.0005,
               0.0005, 0.01, 0.01, 0.01, 0.00005, 0.00005, 0.00005, 0.01, 0.01, 0.01, 0.01]
# A subtask is complete when |qpos[indices] - goal| < bonus_threshold (D4RL BONUS_THRESH).
bonus_threshold: 0.3
subtasks:
  bottom_burner: {indices: [11, 12], goal: [-0.88, -0.01]}
  top_burner: {indices: [15, 16], goal: [-0.92, -0.01]}
  light_switch: {indices: [17, 18], goal: [-0.69, -0.05]}
  slide_cabinet: {indices: [19], goal: [0.37]}
  hinge_cabinet: {indices: [20, 21], goal: [0.0, 1.45]}
  microwave: {indices: [22], goal: [-0.75]}
  kettle: {indices: [23, 24, 25, 26, 27, 28, 29], goal: [-0.23, 0.75, 1.62, 0.99, 0.0, 0.0, -0.06]}
# Task sets (the first is the default): the subtasks an episode is scored on. complete and partial
# share D4RL's KitchenMicrowaveKettleLightSliderV0; mixed is KitchenMicrowaveKettleBottomBurnerLightV0.
task_sets:
  - {name: partial, subtasks: [microwave, kettle, light_switch, slide_cabinet]}
  - {name: mixed, subtasks: [microwave, kettle, bottom_burner, light_switch]}
  - {name: complete, subtasks: [microwave, kettle, light_switch, slide_cabinet]}
ref_min_score: 0.0
ref_max_score: 4.0
ref_source: "D4RL kitchen-*-v0 (d4rl/infos.py): 0 and 4 subtasks"
