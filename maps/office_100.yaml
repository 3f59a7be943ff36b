image: office_100.pgm
resolution: 0.10000000000000001
origin: [0, 0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
