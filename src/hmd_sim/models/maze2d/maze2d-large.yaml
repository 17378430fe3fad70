# Maze2D scene. Rows: '#' wall, 'O' free, 'G' free cell holding the default goal.
# Cell (row r, column c) is the unit square x in [r-0.5, r+0.5], y in [c-0.5, c+0.5].
name: maze2d-large
layout:
  - "############"
  - "#OOOO#OOOOO#"
  - "#O##O#O#O#O#"
  - "#OOOOOO#OOO#"
  - "#O####O###O#"
  - "#OO#O#OOOOO#"
  - "##O#O#O#O###"
  - "#OO#OOO#OGO#"
  - "############"
episode_steps: 800
ref_min_score: 6.7
ref_max_score: 273.99
ref_source: "D4RL maze2d-large-v1 (d4rl/infos.py)"
