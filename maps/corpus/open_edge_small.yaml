# open_edge_small: rooms reaching the image edge, two stretches of outer wall left open (scripts/make_corpus.py)
image: open_edge_small.pgm
resolution: 0.05
origin: [-0.000, -0.000, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
