# Default start poses [x, y, yaw] in the world frame of map_b (written by make_maps).
# close: at the junction, 2.05 m apart as in the paper; far: spread over the map.
close:
  - [8.800, 1.800, 1.5708]
  - [8.800, 3.850, 1.5708]
  - [8.800, 5.900, 1.5708]
far:
  - [3.500, 4.500, 0.0000]
  - [13.500, 4.000, 3.1416]
  - [8.800, 19.500, -1.5708]
