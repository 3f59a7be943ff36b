# TM-RRT exploration parameters of the paper's simulation (Lau et al., RA-L 2022, Sec. IV-A:
# "[rp_dist = 18.0 m, k = 8.0, h = 3.0]"; k is t_pm [s/m], h is h_gain). Keys not given keep the
# defaults of tmrrt::assigner::ExplorationParams (doc/assigner.md lists them all with sources).
strategy: tmrrt          # tmrrt | rrt | greedy | utility | coordinated
cycle_rate: 20.0         # decision cycles per second [Hz]
info_radius: 1.0         # radius of the information gain I [m]
cost_mode: euclidean     # navigation cost C: euclidean | path
invalid_distance: 0.5    # a candidate this close to an invalid point is refused [m]
settle_time: 10.0        # done after this long without a valid frontier [s]

tmrrt:
  lambda: 3.0            # weight of I*f (public code: info_multiplier)
  rp_dist: 18.0          # [m]
  h_rad: 3.0             # hysteresis radius [m]
  h_gain: 3.0            # hysteresis gain (the paper's h)
  t_pm: 8.0              # adaptive duration, time per metre (the paper's k) [s/m]
  z: 10.0                # duration grows up to this distance [m]
  own_history_radius: 0.1    # [m]
  other_history_radius: 0.3  # [m]
  interrupt_near_factor: 1.5
  interrupt_far_factor: 1.5
  non_interrupt_time: 1.2    # [s]
  memory: fallback       # paper: histories and invalid list never forget (can end early)
  interruption: code     # paper: the printed rule, re-targets robots 4.5 m before their goal

rrt:                     # rrt_exploration's defaults
  info_multiplier: 3.0
  hysteresis_radius: 3.0
  hysteresis_gain: 2.0
  delay_after_assignment: 0.5

greedy:                  # explore_lite's defaults
  potential_scale: 3.0
  gain_scale: 1.0
  min_frontier_size: 0.75
  progress_timeout: 30.0
  planner_frequency: 1.0

utility:                 # Burgard et al. 2005
  beta: 0.1
  max_range: 3.5         # TurtleBot3 LDS range [m]
  initial_utility: one
  discount: subtract

coordinated:             # the project's own strategy (doc/assigner.md)
  assignment: minpos     # minpos | joint | independent
  replan_period: 1.0     # every robot re-planned this often [s]
  gain_weight: 1.0       # metres of path one m^2 of visible unknown area is worth [m/m^2]
  switch_margin: 3.0     # a robot's own target scores this much more [m]
  sensor_range: 3.5      # LiDAR range of the gain and the discount [m]
  segment_length: 2.0    # frontier clusters cut into squares of this side [m]
  min_frontier_size: 0.75 # smaller frontier clusters are no targets [m] (explore_lite)
  min_gain: 0.1          # targets seeing less unknown area are not targets [m^2]
  progress_timeout: 30.0 # no 0.5 m of path-cost progress for this long: invalid [s]
  cost: path             # path | euclidean
  gain: visible          # visible | disc
  frontiers: exhaustive  # exhaustive | detected

filter:
  bandwidth: 0.3
  kernel: flat
  gain_radius: 0.5
  min_info_gain: 0.2
  inflation_radius: 0.25
  window_radius: 0.3

detector:
  global_eta: 1.2
  local_eta: 1.2
