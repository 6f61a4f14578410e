# corridor_b: offices: 1.4 m corridor, 20 rooms with 0.7-0.9 m doors (scripts/make_corpus.py)
image: corridor_b.pgm
resolution: 0.05
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
