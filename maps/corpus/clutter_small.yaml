# clutter_small: clutter field: chair legs, 5-10 cm posts, leg-only tables (scripts/make_corpus.py)
image: clutter_small.pgm
resolution: 0.025
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
