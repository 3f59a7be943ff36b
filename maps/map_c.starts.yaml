# Default start poses [x, y, yaw] in the world frame of map_c (written by make_maps).
# close: at the junction, 2.05 m apart as in the paper; far: spread over the map.
close:
  - [12.000, 14.500, 0.0000]
  - [9.950, 14.500, 3.1416]
  - [14.050, 14.500, 0.0000]
far:
  - [12.000, 2.000, 1.5708]
  - [12.000, 52.000, -1.5708]
  - [2.000, 41.000, 0.0000]
