# Maze2D scene. Rows: '#' wall, 'O' free, 'G' free cell holding the default goal.
# Cell (row r, column c) is the unit square x in [r-0.5, r+0.5], y in [c-0.5, c+0.5].
name: maze2d-medium
layout:
  - "########"
  - "#OO##OO#"
  - "#OO#OOO#"
  - "##OOO###"
  - "#OO#OOO#"
  - "#O#OO#O#"
  - "#OOO#OG#"
  - "########"
episode_steps: 600
ref_min_score: 13.13
ref_max_score: 277.39
ref_source: "D4RL maze2d-medium-v1 (d4rl/infos.py)"
