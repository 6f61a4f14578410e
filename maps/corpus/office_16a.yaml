# office_16a: offices: 2.0 m corridor, 16 rooms with 0.8-1.0 m doors (scripts/make_corpus.py)
image: office_16a.pgm
resolution: 0.05
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
