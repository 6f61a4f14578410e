# open_edge_a: rooms reaching the image edge, three stretches of outer wall left open (scripts/make_corpus.py)
image: open_edge_a.pgm
resolution: 0.05
origin: [-0.000, -0.000, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
