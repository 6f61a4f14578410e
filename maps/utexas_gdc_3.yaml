image: utexas_gdc_3.pgm
resolution: 0.05000
origin: [-60.45, -23.4, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

