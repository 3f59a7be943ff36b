#include "tmrrt/assigner/tmrrt_equations.h"

#include <algorithm>
#include <limits>

namespace tmrrt::assigner {

double hysteresisGain(double distance, double h_rad, double h_gain) {
  return distance <= h_rad ? h_gain : 1.0;
}

double relativeDistanceFactor(const Eigen::Vector2d& frontier,
                              const std::vector<Eigen::Vector2d>& other_goals, double rp_dist) {
  if (other_goals.empty()) return 1.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& g : other_goals) nearest = std::min(nearest, (g - frontier).norm());
  return std::clamp(nearest / rp_dist, 0.01, 1.0);
}

double adaptiveDuration(double distance, double t_pm, double lower, double z) {
  if (distance < lower) return t_pm;
  if (distance <= z) return t_pm * distance;
  return t_pm * z;
}

double adaptiveDuration(double distance, const TmrrtParams& p) {
  return adaptiveDuration(distance, p.t_pm, p.durationMinDistance(), p.z);
}

double revenue(double lambda, double h, double info_gain, double f, double cost) {
  return lambda * h * info_gain * f - cost;
}

bool interruptible(double distance_to_goal, const TmrrtParams& p) {
  const bool skip = distance_to_goal > p.interrupt_near_factor * p.h_rad &&
                    distance_to_goal <= p.interrupt_far_factor * p.rp_dist;
  return !skip;
}

bool interruptibleAsCode(double distance_to_goal, double elapsed, const TmrrtParams& p) {
  if (distance_to_goal >= p.h_rad && distance_to_goal <= 1.5 * p.rp_dist) return false;
  if (elapsed > p.non_interrupt_time && distance_to_goal <= p.h_rad) return false;
  return true;
}

}  // namespace tmrrt::assigner
