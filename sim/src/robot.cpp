#include "tmrrt/sim/robot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmrrt::sim {

map2d::GridInfo SimRobot::mapGeometry(const World& world, const Pose2D& start, double res) {
  const auto& wi = world.info();
  const Pose2D inv = inverse(start);
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (double cx : {wi.origin_x, wi.origin_x + wi.width * wi.resolution})
    for (double cy : {wi.origin_y, wi.origin_y + wi.height * wi.resolution}) {
      const Pose2D c = compose(inv, {cx, cy, 0.});
      x0 = std::min(x0, c.x), x1 = std::max(x1, c.x), y0 = std::min(y0, c.y),
      y1 = std::max(y1, c.y);
    }
  constexpr double kMargin = 1.0;  // [m] room for localisation drift
  map2d::GridInfo g;
  g.resolution = res;
  g.origin_x = std::floor((x0 - kMargin) / res) * res;
  g.origin_y = std::floor((y0 - kMargin) / res) * res;
  g.width = static_cast<int>(std::ceil((x1 + kMargin - g.origin_x) / res));
  g.height = static_cast<int>(std::ceil((y1 + kMargin - g.origin_y) / res));
  return g;
}

SimRobot::SimRobot(std::size_t idx, const Pose2D& s, const World& world, const SimConfig& config,
                   std::uint64_t seed)
    : index(idx),
      start(s),
      truth(s),
      rng(seed),
      mapper(mapGeometry(world, s, config.mapping.resolution), config.mapping),
      costmap(mapper.info(), config.navigator, config.robot.radius),
      navigator(config.navigator, config.robot, costmap),
      publisher(mapper.info()),
      noise_(config.localisation_noise) {
  trace.emplace_back(s.x, s.y);
}

Pose2D SimRobot::believed() const {
  const Pose2D local = compose(inverse(start), truth);
  return {local.x + drift_error.x, local.y + drift_error.y, wrapAngle(local.yaw + drift_error.yaw)};
}

void SimRobot::drift(double ds, double dyaw) {
  if (!noise_.enabled || (ds <= 0. && dyaw == 0.)) return;
  std::normal_distribution<double> n01(0., 1.);
  const double sq = std::sqrt(std::max(0., ds)), sr = std::sqrt(std::abs(dyaw));
  drift_error.x += noise_.xy_std_per_m * sq * n01(rng);
  drift_error.y += noise_.xy_std_per_m * sq * n01(rng);
  drift_error.yaw += noise_.yaw_std_per_m * sq * n01(rng) + noise_.yaw_std_per_rad * sr * n01(rng);
}

}  // namespace tmrrt::sim
