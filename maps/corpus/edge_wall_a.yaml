# edge_wall_a: outer wall on the image's two outermost pixels, no margin (scripts/make_corpus.py)
image: edge_wall_a.pgm
resolution: 0.05
origin: [-0.000, -0.000, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
