# Locomotion scene: gym's Hopper with D4RL's conventions (docs/scenes.md, "Hopper and Walker2d").
name: hopper
model: hopper.xml             # MJCF beside this file
frame_skip: 4                 # dt = 0.002 s x 4 = 0.008 s
episode_steps: 1000           # gym's TimeLimit for Hopper-v2
forward_reward_weight: 1.0    # reward = w_f * dx/dt + healthy_reward - ctrl_cost_weight * |a|^2
healthy_reward: 1.0
ctrl_cost_weight: 0.001
reset_noise_scale: 0.005      # qpos0 + U(+-s), qvel U(+-s)
velocity_clip: 10.0           # observation = qpos[1:] ++ clip(qvel, +-10)
# Healthy (the episode goes on) while every bound holds strictly; otherwise it terminates.
healthy_z: [0.7, .inf]        # torso height qpos[1]
healthy_angle: [-0.2, 0.2]    # torso pitch qpos[2] (rad)
healthy_state_max: 100.0      # |qpos[2:]| and |qvel| below this; 0 = no such check
ref_min_score: -20.272305
ref_max_score: 3234.3
ref_source: "D4RL hopper-*-v2 (d4rl/infos.py, the -random-v0 and expert constants)"
