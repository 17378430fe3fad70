# Maze2D scene. Rows: '#' wall, 'O' free, 'G' free cell holding the default goal.
# Cell (row r, column c) is the unit square x in [r-0.5, r+0.5], y in [c-0.5, c+0.5].
name: maze2d-umaze
layout:
  - "#####"
  - "#GOO#"
  - "###O#"
  - "#OOO#"
  - "#####"
episode_steps: 300
ref_min_score: 23.85
ref_max_score: 161.86
ref_source: "D4RL maze2d-umaze-v1 (d4rl/infos.py)"
