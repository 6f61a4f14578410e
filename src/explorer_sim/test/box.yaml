# Test world: a 6 x 4 m box room with 0.2 m walls; free inside [0.2, 5.8] x [0.2, 3.8].
image: box.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
