// The simulated navigator's costmap as costmap_2d publishes its grid (nav_msgs/OccupancyGrid), so
// clients written against move_base read the values they expect.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include "tmrrt/sim/costmap.h"

namespace tmrrt::plugins::sim {

/// \brief The inflation of the published values (costmap_2d's inflation layer parameters).
struct CostmapValueParams {
  double inscribed_radius{0.22};  ///< [m] the robot's radius
  double inflation_radius{0.5};   ///< [m] cells farther from an obstacle are free (0)
  double cost_scaling_factor{
      10.};  ///< [1/m] decay of the inflation cost beyond the inscribed radius
};

/// costmap_2d's published value of a planning cell at distance `d` [m] from the nearest occupied
/// cell: 100 on the obstacle (d = 0), 99 within the inscribed radius, 1-98 decaying as
/// 252 exp(-cost_scaling_factor (d - inscribed)) through costmap_2d's translation
/// 1 + 97 (cost - 1) / 251 out to the inflation radius, 0 beyond.
std::int8_t inflationValue(double d, const CostmapValueParams& params);

/// The planning grid of `costmap` (its resolution and origin) in costmap_2d's convention:
/// -1 unknown (every map cell under the planning cell unknown), 100 lethal (an occupied map cell),
/// 99 inscribed (the navigator cannot put the robot's centre there: any planning cell its plans
/// treat as lethal, at least the inscribed radius), 1-98 inflation (inflationValue), 0 free.
/// `map_states` are the robot map's cell states (map2d::Cell, row-major, the costmap's map grid).
nav_msgs::OccupancyGrid costmapGrid(const tmrrt::sim::Costmap& costmap,
                                    const std::vector<std::int8_t>& map_states,
                                    const CostmapValueParams& params, const std::string& frame_id,
                                    const ros::Time& stamp);

}  // namespace tmrrt::plugins::sim
