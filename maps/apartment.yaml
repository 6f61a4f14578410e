# Apartment: living room, kitchen, hallway, two bedrooms, bathroom, furniture (12 x 9 m).
image: apartment.pgm
resolution: 0.05
origin: [-0.50, -0.50, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
