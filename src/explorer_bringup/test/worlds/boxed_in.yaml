# A robot boxed in: a 1.55 m square box whose only opening is a 0.20 m slit (the Kobuki is 0.354 m
# wide), inside a 4 x 4 m room that the lidar sees through the slit. (boxed_in.test)
image: boxed_in.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
