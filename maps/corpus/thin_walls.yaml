# thin_walls: walls one 0.03 m pixel thick, diagonal partitions (scripts/make_corpus.py)
image: thin_walls.pgm
resolution: 0.03
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
