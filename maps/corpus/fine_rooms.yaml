# fine_rooms: rooms at 0.02 m per pixel (scripts/make_corpus.py)
image: fine_rooms.pgm
resolution: 0.02
origin: [-0.300, -0.300, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
