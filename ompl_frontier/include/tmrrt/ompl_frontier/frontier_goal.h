// The goal "reach a state next to unknown space", so that OMPL's planners and the benchmark can
// compare against RRTFrontier on the same problem.
#pragma once

#include <memory>
#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>
#include <opencv2/core.hpp>

#include "tmrrt/map2d/map2d.h"

namespace tmrrt::ompl_frontier {

/// \brief Goal region: states whose neighbourhood within `radius` [m] holds unknown space.
///
/// distanceGoal() is the distance [m] from the centre of the state's cell to the centre of the
/// nearest unknown cell (cells outside the map are unknown; 0 outside the map), from an exact
/// Euclidean distance transform computed once. Satisfied when it is <= `radius`. Sampleable:
/// sampleGoal() draws the centre of a uniformly chosen frontier cell (free with an unknown
/// 8-neighbour), which satisfies the goal because `radius` must be >= sqrt(2) cells. The map is a
/// fixed snapshot; make a new goal for a new map.
class FrontierGoal : public ompl::base::GoalSampleableRegion {
 public:
  /// Throws std::invalid_argument naming `radius` if it is below sqrt(2) x resolution.
  FrontierGoal(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const map2d::Map2D> map,
               double radius);
  double distanceGoal(const ompl::base::State* st) const override;
  /// distanceGoal(st) <= radius (inclusive, so that a radius of exactly sqrt(2) cells works).
  bool isSatisfied(const ompl::base::State* st) const override { return isSatisfied(st, nullptr); }
  bool isSatisfied(const ompl::base::State* st, double* distance) const override;
  void sampleGoal(ompl::base::State* st) const override;
  unsigned int maxSampleCount() const override;
  /// Seed the goal sampler (it otherwise takes the next seed of ompl::RNG's global sequence).
  void setSeed(std::uint_fast32_t seed) { rng_.setLocalSeed(seed); }
  double radius() const { return threshold_; }
  const std::vector<map2d::CellIndex>& frontierCells() const { return cells_; }

 private:
  std::shared_ptr<const map2d::Map2D> map_;
  cv::Mat distance_;  ///< CV_32F, (height + 2) x (width + 2) with a ring of outside cells [cells]
  std::vector<map2d::CellIndex> cells_;
  mutable ompl::RNG rng_;
};

}  // namespace tmrrt::ompl_frontier
