// Coverage of the observable area by the robots' maps, kept up to date from map changes.
#pragma once

#include <vector>

#include "tmrrt/sim/observability.h"
#include "tmrrt/sim/occupancy_mapper.h"

namespace tmrrt::sim {

/// \brief Each observable world cell is looked up in every robot's map (nearest cell after the
/// robot's start transform, as a known-pose map merge warps a map with nearest-neighbour sampling).
/// The inverse lookup lets each map change update the counts in O(1). Tracks the seen cells
/// (Observability::seen) and, among them, the observable (explorable) ones that coverage() is about.
class CoverageTracker {
 public:
  CoverageTracker(const World& world, const Observability& obs, const std::vector<Pose2D>& starts,
                  const std::vector<map2d::GridInfo>& robot_maps);

  /// Robot `r`'s map cells changed state.
  void apply(std::size_t r, const std::vector<CellChange>& changes);

  /// Fraction of observable cells known free in some robot's map.
  double coverage() const { return total_ ? static_cast<double>(covered_) / total_ : 0.; }
  /// Fraction known free in robot r's own map.
  double robotCoverage(std::size_t r) const {
    return total_ ? static_cast<double>(robot_covered_[r]) / total_ : 0.;
  }
  std::size_t observableCells() const { return total_; }
  /// Fraction of the seen cells (every cell a sampled pose marks free) known free in some map.
  double seenCoverage() const { return seen_total_ ? static_cast<double>(seen_covered_) / seen_total_ : 0.; }
  std::size_t seenCells() const { return seen_total_; }
  /// World cell indices of the observable cells (coverage order).
  const std::vector<int>& cells() const { return cells_; }
  /// Is observable cell k (index into cells()) covered?
  bool covered(std::size_t k) const { return count_[k] > 0; }

 private:
  struct Lookup {
    std::vector<int> head;  ///< per robot-map cell: first observable cell mapped to it, -1 none
    std::vector<int> next;  ///< per observable cell: next one mapped to the same robot cell
  };
  std::vector<int> cells_;  ///< the observable cells first (total_ of them), then the other seen ones
  std::vector<Lookup> lookup_;
  std::vector<std::uint8_t> count_;
  std::vector<std::size_t> robot_covered_;
  std::size_t covered_{0}, total_{0};
  std::size_t seen_covered_{0}, seen_total_{0};
};

}  // namespace tmrrt::sim
