// Cost-utility coordination of Burgard, Moors, Stachniss, Schneider, "Coordinated multi-robot
// exploration", IEEE Transactions on Robotics 21(3), 2005 (DOI 10.1109/TRO.2004.839232).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/path_cost.h"
#include "tmrrt/assigner/strategy.h"

namespace tmrrt::assigner {

/// P(d) = 1 - d / max_range for d < max_range, else 0: the probability that a target at distance d
/// from an assigned target is covered by the robot's sensor there.
double visibilityProbability(double distance, double max_range);

/// \brief Burgard et al.'s assignment ("utility").
///
/// Targets t = the filter's frontier centres, U_t = 1 (or I_t with initial_utility: info_gain).
/// The open goals of busy robots count as already assigned targets: the utility around each is
/// reduced first. Then, while an idle robot and a target are left: (i, t) = argmax U_t - beta V_t^i
/// (V = cost_mode cost [m]); t goes to robot i; every other target t' is reduced by
/// U_t' <- U_t' - P(|t - t'|) (discount: subtract, the paper's Table I) or
/// U_t' <- U_t' (1 - P(|t - t'|)) (discount: multiply). Re-run every cycle for idle robots only
/// (the paper re-assigns all robots whenever a target is reached). No timeout, no blacklist.
class UtilityStrategy : public AssignmentStrategy {
 public:
  UtilityStrategy() = default;
  std::string name() const override { return "utility"; }
  void configure(const ExplorationParams& params) override;
  void reset() override { cost_.reset(); }
  std::vector<Decision> assign(const AssignmentInput& input) override;

  /// The initial utilities of input.frontiers after the busy robots' goals were discounted.
  std::vector<double> initialUtilities(const AssignmentInput& input) const;
  /// Reduce `utility` around target `t` [m] with the configured discount.
  void discountAround(const AssignmentInput& input, const Eigen::Vector2d& t,
                      std::vector<double>& utility) const;

 private:
  UtilityParams p_;
  NavigationCost cost_;
};

}  // namespace tmrrt::assigner
