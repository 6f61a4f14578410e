# hall_b: open hall 20 x 19 m (wider than the 12 m lidar range), pillars, tables (scripts/make_corpus.py)
image: hall_b.pgm
resolution: 0.05
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
