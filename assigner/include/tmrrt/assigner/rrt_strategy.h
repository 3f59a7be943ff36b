// rrt_exploration's assigner (Umari & Mukhopadhyay, "Autonomous robotic exploration based on
// multiple rapidly-exploring randomized trees", IROS 2017), the baseline "RRT exploration".
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/strategy.h"

namespace tmrrt::assigner {

/// \brief rrt_exploration's assigner ("rrt"), faithful to its code except for the discount's unit.
///
/// Per cycle, unless within delay_after_assignment of the last assignment (the reference sleeps;
/// here the input clock is compared, nothing blocks):
///  - a robot is busy while its goal is PENDING / ACTIVE; the others are available;
///  - I'_c = I_c - sum over every robot's assigned point g (its open goal, else its last goal, else
///    its position at the first cycle - the reference's `assigned_point`) of the unknown area
///    within info_radius of both c and g [m^2] (the reference subtracts 1 per cell from a value in
///    m^2);
///  - for available robots, R = info_multiplier * I'_c * (hysteresis_gain if |x_r - c| <=
///    hysteresis_radius else 1) - |x_r - c|;
///  - if no robot is available, busy robots are scored the same way, except that a centroid within
///    hysteresis_radius of the robot's own goal uses the undiscounted I times hysteresis_gain (the
///    reference's `len(na) < 1` branch);
///  - ONE arg-max (robot, centroid) goal is sent; no timeout, no blacklist, no memory.
class RrtStrategy : public AssignmentStrategy {
 public:
  RrtStrategy() = default;
  std::string name() const override { return "rrt"; }
  void configure(const ExplorationParams& params) override;
  void reset() override;
  std::vector<Decision> assign(const AssignmentInput& input) override;

  /// The discounted information gains I' of input.frontiers [m^2] given the assigned points.
  std::vector<double> discountedGains(const AssignmentInput& input,
                                      const std::vector<Eigen::Vector2d>& assigned_points) const;
  /// The reference's assigned_point of every robot for this input.
  std::vector<Eigen::Vector2d> assignedPoints(const AssignmentInput& input);
  /// Is robot busy in the reference's sense (goal PENDING or ACTIVE)?
  static bool busy(const RobotState& r);

 private:
  RrtParams p_;
  double info_radius_{1.0};                                           ///< [m]
  double next_assignment_{-std::numeric_limits<double>::infinity()};  ///< [s]
  std::vector<Eigen::Vector2d> assigned_;  ///< last assigned point per robot
  std::vector<bool> has_assigned_;
};

}  // namespace tmrrt::assigner
