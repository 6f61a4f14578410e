# large_a: large floor: rooms by partition, 2 m corridors across blocks over 14 m (scripts/make_corpus.py)
image: large_a.pgm
resolution: 0.05
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
