# Maze: 8 x 8 cells of 2 m, 1.85 m corridors, seeded, with loops (16 x 16 m).
image: maze.pgm
resolution: 0.05
origin: [-0.50, -0.50, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
