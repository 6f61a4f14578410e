# corridor_a: long winding corridor (1.79 m wide) with 4 small rooms off it (scripts/make_corpus.py)
image: corridor_a.pgm
resolution: 0.05
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
