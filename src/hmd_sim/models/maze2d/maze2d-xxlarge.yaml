# Maze2D scene. Rows: '#' wall, 'O' free, 'G' free cell holding the default goal.
# Cell (row r, column c) is the unit square x in [r-0.5, r+0.5], y in [c-0.5, c+0.5].
# XXLarge: designed for hmd_ros. 18x24 = four times the area of Large; a depth-first maze on
# an 8x11 lattice of cells with loops added until the longest shortest path is 41 cells.
name: maze2d-xxlarge
layout:
  - "########################"
  - "#O#OOOOOOOOO#OOO#OOOOOO#"
  - "#O#####O###O#O#O#O#O##O#"
  - "#O#OOOOO#OOOOOOOOO#OOOO#"
  - "#O#O#######O#O#O########"
  - "#O#OOOOOOO#OOOOOOOOOOOO#"
  - "#O#O#O###O#####O#O#O##O#"
  - "#OOOOOOO#OOOOOOOOOOOOOO#"
  - "###O#O#O#####O#O#O####O#"
  - "#OOOOOOOOOOOOO#OOO#O##O#"
  - "#O#O#O#O#O#O###O###O##O#"
  - "#OOOOOOOOOOOOOOO#OOO##O#"
  - "###O#O#O#O###O#O#O####O#"
  - "#OOO#OOOOOOO#O#O#OOO##O#"
  - "#O###O###O#O#O#O#O#O##O#"
  - "#O###O###O#O#O#O#O#O##O#"
  - "#OOOOOOOOOOOOO#OOO#OOGO#"
  - "########################"
episode_steps: 1300
ref_min_score: 5.3
ref_max_score: 746.88
ref_source: "hmd_reference_scores --scene maze2d-xxlarge --episodes 100 --seed 0: random policy (stderr 2.87) / waypoint expert (stderr 21.9)"
