image: map.pgm
resolution: 0.020000
origin: [-0.025000, -0.025000, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196

