# coarse_small: rooms at 0.1 m per pixel, walls one pixel thick (scripts/make_corpus.py)
image: coarse_small.pgm
resolution: 0.1
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
