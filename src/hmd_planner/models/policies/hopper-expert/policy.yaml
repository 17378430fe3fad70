# SAC actor for the hopper-expert datasets (make collect SCENE=hopper KIND=expert).
scene: hopper
kind: expert
step: 530000                 # SAC environment steps when this actor was saved
probe_normalized_return: 101.1   # mean over 20000 sampled-action steps
target_normalized_return: 100
sac_run: |
  scene: hopper
  total_steps: 1000000
  random_steps: 10000
  batch: 256
  buffer_capacity: 1000000
  eval_every: 10000
  eval_episodes: 5
  checkpoint_every: 50000
  seed: 0
  hidden: 256
  learning_rate: 0.00029999999999999997
  discount: 0.98999999999999999
  polyak: 0.0050000000000000001
selected_by: scripts/select-policy hopper expert 100 over the snapshots at steps 460000-530000 with evaluations above 90 (probe.csv)
commit: 0d6eed6
