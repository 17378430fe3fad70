# Locomotion scene: gym's Walker2d with D4RL's conventions (docs/scenes.md, "Hopper and Walker2d").
name: walker2d
model: walker2d.xml           # MJCF beside this file
frame_skip: 4                 # dt = 0.002 s x 4 = 0.008 s
episode_steps: 1000           # gym's TimeLimit for Walker2d-v2
forward_reward_weight: 1.0    # reward = w_f * dx/dt + healthy_reward - ctrl_cost_weight * |a|^2
healthy_reward: 1.0
ctrl_cost_weight: 0.001
reset_noise_scale: 0.005      # qpos0 + U(+-s), qvel U(+-s)
velocity_clip: 10.0           # observation = qpos[1:] ++ clip(qvel, +-10)
# Healthy (the episode goes on) while every bound holds strictly; otherwise it terminates.
healthy_z: [0.8, 2.0]         # torso height qpos[1]
healthy_angle: [-1.0, 1.0]    # torso pitch qpos[2] (rad)
healthy_state_max: 0.0        # Walker2d has no state-magnitude check
ref_min_score: 1.629008
ref_max_score: 4592.3
ref_source: "D4RL walker2d-*-v2 (d4rl/infos.py, the -random-v0 and expert constants)"
