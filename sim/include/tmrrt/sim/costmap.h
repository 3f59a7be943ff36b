// The navigator's inflated costmap on the robot's own map, kept up to date incrementally, and the
// coarser grid the planner searches.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "tmrrt/sim/config.h"
#include "tmrrt/sim/occupancy_mapper.h"

namespace tmrrt::sim {

/// \brief Inflation by counting: every occupied cell adds 1 to the lethal counter of the cells
/// within the lethal radius (robot radius + margin) and to the caution counter within the caution
/// radius, so a map change costs a disc stamp instead of a full distance transform. The planning
/// grid (cells of `plan_downsample` x `plan_downsample` map cells) takes the cheapest of its map
/// cells; it is lethal only when all of them are, which the margin check of SimConfig makes safe.
class Costmap {
 public:
  static constexpr float kLethal = 1e30f;

  Costmap(const map2d::GridInfo& info, const NavigatorParams& nav, double robot_radius);

  /// Apply map state changes (from OccupancyMapper::integrate).
  void apply(const std::vector<CellChange>& changes);
  /// Recompute the planning cells touched since the last refresh.
  void refresh();
  /// Incremented by refresh() whenever a planning cost changed (plans on equal versions agree).
  std::uint64_t version() const { return version_; }

  const map2d::GridInfo& info() const { return info_; }
  bool lethal(int map_index) const { return lethal_[static_cast<std::size_t>(map_index)] > 0; }

  // --- planning grid ---------------------------------------------------------------------------
  int planWidth() const { return pw_; }
  int planHeight() const { return ph_; }
  double planResolution() const { return info_.resolution * k_; }
  /// Cost of entering a planning cell (>= 1, kLethal if not traversable). Call refresh() first.
  float planCost(int pindex) const { return pcost_[static_cast<std::size_t>(pindex)]; }
  /// No planning cost below kLethal exceeds this now (the cost model's largest, or the escape's).
  float maxPlanCost() const { return max_cost_; }
  /// All planning costs, row-major (planWidth() x planHeight()). Call refresh() first.
  const float* planCosts() const { return pcost_.data(); }
  /// Planning cell of a map-frame point; -1 outside.
  int planCellOf(double x, double y) const;
  /// Does planning cell `pindex` hold a free map cell?
  bool planHasFree(int pindex) const;
  /// Map-frame centre of a planning cell [m].
  void planCellCentre(int pindex, double& x, double& y) const;
  /// Raise the planning costs around discs of `radius` [m] at `centres` (map frame [m]) as if
  /// they were occupied (lethal within radius + the lethal radius, caution within radius + the
  /// caution radius), until popTemporaryObstacles(): other robots, which the map itself does not
  /// hold (mapping.filter_robots). Refreshes the planning grid first; no apply() until the pop.
  void pushTemporaryObstacles(const std::vector<Eigen::Vector2d>& centres, double radius);
  /// Undo pushTemporaryObstacles (the map's own costs come back).
  void popTemporaryObstacles();
  /// Let a plan leave an inflated pocket: lethal planning cells within `radius` [m] of planning
  /// cell `start` that hold no occupied map cell cost `cost` until closeEscape() (move_base-like
  /// navigators get out of the inflation they were pushed into; the walls themselves stay lethal).
  void openEscape(int start, double radius, float cost);
  void closeEscape();
  /// Is any map cell within `radius` [m] of (x, y) occupied? (goal-in-obstacle test)
  bool occupiedNear(double x, double y, double radius) const;

 private:
  void stamp(int index, const std::vector<int>& offsets_x, const std::vector<int>& offsets_y,
             std::vector<std::uint16_t>& counts, int delta);
  void markPlanDirty(int x, int y);

  map2d::GridInfo info_;
  NavigatorParams nav_;
  int k_{1};
  std::vector<std::int8_t> state_;
  std::vector<std::uint16_t> lethal_, caution_;
  std::vector<int> lethal_dx_, lethal_dy_, caution_dx_, caution_dy_;
  int pw_{0}, ph_{0};
  std::vector<float> pcost_;
  double lethal_radius_{0.}, caution_radius_{0.};  ///< inflation radii [m]
  std::vector<std::pair<int, float>>
      temporary_;  ///< planning cells pushTemporaryObstacles raised, old costs
  std::vector<std::pair<int, float>> escape_;  ///< planning cells openEscape changed, old costs
  // The last pushTemporaryObstacles' discs and the raised cost it computed per planning cell
  // (those not lethal on the map), valid until refresh() sees a map change in their bounding box
  // [planning cells]: the next push of the same discs reuses them.
  std::vector<Eigen::Vector2d> temp_centres_;
  double temp_radius_{-1.};
  std::vector<std::pair<int, float>> temp_best_;
  bool temp_valid_{false};
  int temp_x0_{0}, temp_y0_{0}, temp_x1_{-1}, temp_y1_{-1};
  std::vector<std::uint8_t> pdirty_;
  std::vector<int> pdirty_list_;
  std::uint64_t version_{0};
  float base_max_cost_{1.f};  ///< 1 + caution extra + unknown extra
  float max_cost_{1.f};       ///< maxPlanCost()
};

}  // namespace tmrrt::sim
