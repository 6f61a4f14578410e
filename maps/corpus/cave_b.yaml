# cave_b: organic cave, curved walls one pixel thick (scripts/make_corpus.py)
image: cave_b.pgm
resolution: 0.032
origin: [-0.200, -0.200, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
