# doors_small: rooms joined by 0.5-0.7 m doors (robot 0.354 m wide) (scripts/make_corpus.py)
image: doors_small.pgm
resolution: 0.05
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
