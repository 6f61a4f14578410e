# Office: 2 m corridor, 12 furnished rooms of 5 x 7 m with 1 m doors (30 x 16 m).
image: office.pgm
resolution: 0.05
origin: [-0.50, -0.50, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
