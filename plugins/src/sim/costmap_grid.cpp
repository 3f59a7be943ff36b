#include "tmrrt/plugins/sim/costmap_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmrrt::plugins::sim {

namespace {
using map2d::Cell;
constexpr std::int8_t kUnknown = -1, kFree = 0, kInscribed = 99, kLethal = 100;
}  // namespace

std::int8_t inflationValue(double d, const CostmapValueParams& params) {
  if (!(d > 0.)) return kLethal;
  if (d <= params.inscribed_radius) return kInscribed;
  if (d > params.inflation_radius) return kFree;
  // costmap_2d: cost 252 exp(-k (d - r)) in [1, 252], published as 1 + 97 (cost - 1) / 251.
  const double cost =
      std::floor(252. * std::exp(-params.cost_scaling_factor * (d - params.inscribed_radius)));
  if (cost < 1.) return kFree;
  return static_cast<std::int8_t>(1 + (97 * (static_cast<int>(cost) - 1)) / 251);
}

nav_msgs::OccupancyGrid costmapGrid(const tmrrt::sim::Costmap& costmap,
                                    const std::vector<std::int8_t>& map_states,
                                    const CostmapValueParams& params, const std::string& frame_id,
                                    const ros::Time& stamp) {
  const auto& info = costmap.info();
  const int pw = costmap.planWidth(), ph = costmap.planHeight();
  const double res = costmap.planResolution();
  const int k = std::max(1, static_cast<int>(std::lround(res / info.resolution)));
  const std::size_t n = static_cast<std::size_t>(pw) * static_cast<std::size_t>(ph);
  nav_msgs::OccupancyGrid g;
  g.header.stamp = stamp;
  g.header.frame_id = frame_id;
  g.info.map_load_time = stamp;
  g.info.resolution = static_cast<float>(res);
  g.info.width = static_cast<std::uint32_t>(pw);
  g.info.height = static_cast<std::uint32_t>(ph);
  g.info.origin.position.x = info.origin_x;
  g.info.origin.position.y = info.origin_y;
  g.info.origin.orientation.w = 1.;
  g.data.assign(n, kFree);
  if (map_states.size() != static_cast<std::size_t>(info.width) * info.height) return g;

  // Per planning cell: does it hold an occupied / a known map cell?
  std::vector<std::uint8_t> occupied(n, 0), known(n, 0);
  for (int y = 0; y < info.height; ++y)
    for (int x = 0; x < info.width; ++x) {
      const auto s = static_cast<Cell>(map_states[static_cast<std::size_t>(y) * info.width + x]);
      if (s == Cell::Unknown) continue;
      const std::size_t p = static_cast<std::size_t>(y / k) * pw + static_cast<std::size_t>(x / k);
      known[p] = 1;
      if (s == Cell::Occupied) occupied[p] = 1;
    }
  // Distance to the nearest occupied planning cell within the inflation radius [m]: a disc
  // stamped around each occupied cell (centre to centre).
  const int r = static_cast<int>(std::ceil(params.inflation_radius / res));
  std::vector<float> dist(n, std::numeric_limits<float>::infinity());
  for (int py = 0; py < ph; ++py)
    for (int px = 0; px < pw; ++px) {
      if (!occupied[static_cast<std::size_t>(py) * pw + px]) continue;
      for (int dy = -r; dy <= r; ++dy) {
        const int y = py + dy;
        if (y < 0 || y >= ph) continue;
        for (int dx = -r; dx <= r; ++dx) {
          const int x = px + dx;
          if (x < 0 || x >= pw) continue;
          const float d = static_cast<float>(res * std::hypot(dx, dy));
          float& cell = dist[static_cast<std::size_t>(y) * pw + x];
          cell = std::min(cell, d);
        }
      }
    }
  for (std::size_t p = 0; p < n; ++p) {
    std::int8_t v = inflationValue(dist[p], params);
    if (v < kInscribed && costmap.planCost(static_cast<int>(p)) >= tmrrt::sim::Costmap::kLethal)
      v = kInscribed;  // the navigator's own inflation (robot radius + margin) reaches here
    // costmap_2d's inflation leaves unknown cells unknown below the inscribed cost.
    if (v < kInscribed && !known[p]) v = kUnknown;
    g.data[p] = v;
  }
  return g;
}

}  // namespace tmrrt::plugins::sim
