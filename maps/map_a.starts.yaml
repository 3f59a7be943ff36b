# Default start poses [x, y, yaw] in the world frame of map_a (written by make_maps).
# close: at the junction, 2.05 m apart as in the paper; far: spread over the map.
close:
  - [5.000, 4.800, 1.5708]
  - [2.950, 4.800, 3.1416]
  - [7.050, 4.800, 0.0000]
far:
  - [1.200, 4.800, 0.0000]
  - [8.800, 4.800, 3.1416]
  - [5.000, 10.800, -1.5708]
