# Annex: main room with small clutter, a room behind a 0.25 m slit, a closed room (10 x 7 m).
image: annex.pgm
resolution: 0.05
origin: [-0.50, -0.50, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
