# large_b: large floor at 0.1 m: rooms and corridors, walls one pixel thick (scripts/make_corpus.py)
image: large_b.pgm
resolution: 0.1
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
