# Maze2D scene. Rows: '#' wall, 'O' free, 'G' free cell holding the default goal.
# Cell (row r, column c) is the unit square x in [r-0.5, r+0.5], y in [c-0.5, c+0.5].
name: maze2d-giant
layout:
  - "################"
  - "#O#OOOOOO##OOOO#"
  - "#O#O##O#O#OO##O#"
  - "#OOO#OO#OOO#OOO#"
  - "#O###O######O#O#"
  - "#OOO#OOO#OOOO#O#"
  - "###O#O#OO#O#O###"
  - "#OOO#OO#OOO#OOO#"
  - "#O#O#O######O#O#"
  - "#O###OOO#OOO##O#"
  - "#OOOOO#OOO#OOOG#"
  - "################"
episode_steps: 1000
ref_min_score: 4.7
ref_max_score: 610.26
ref_source: "hmd_reference_scores --scene maze2d-giant --episodes 100 --seed 0: random policy (stderr 2.59) / waypoint expert (stderr 19.37)"
