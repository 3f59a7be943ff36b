// A simple nearest-frontier goal picker that drives a fleet through RobotInterface only: the
// benchmark's workload and a baseline. Not the project's exploration system (assigner/).
#pragma once

#include <vector>

#include "tmrrt/assigner/robot_interface.h"

namespace tmrrt::sim {

/// \brief Parameters of the nearest-frontier picker.
struct FrontierExplorerParams {
  double period{1.};              ///< how often each robot's goal is re-checked [s]
  double min_goal_distance{0.5};  ///< ignore frontiers closer than this to the robot [m]
  double clearance{0.3};          ///< no occupied cell within this distance of a goal [m]
  double separation{1.5};         ///< keep goals this far from other robots' goals [m]
  double blacklist_radius{0.5};   ///< aborted goals exclude frontiers within this distance [m]
  int min_unknown_neighbours{1};  ///< a frontier cell has at least this many unknown 8-neighbours
};

/// \brief Each idle robot gets the nearest frontier cell (free, next to unknown) by BFS over the
/// free cells of its own map; a goal that stops being a frontier is replaced; aborted goals are
/// blacklisted. done() once no robot finds a frontier.
class NearestFrontierExplorer {
 public:
  explicit NearestFrontierExplorer(assigner::RobotInterface& robots,
                                   FrontierExplorerParams params = {});
  /// Call once per simulation step (acts at most every `period` per robot, or on a status change).
  void update();
  bool done() const { return done_; }

 private:
  struct RobotState {
    bool has_goal{false};
    assigner::Pose2D goal;
    std::vector<assigner::Pose2D> blacklist;
    double next_check{0.};
    bool exhausted{false};
    assigner::GoalStatus last_status{assigner::GoalStatus::NoGoal};
  };
  bool pick(std::size_t i, const map2d::Map2D& map, const assigner::Pose2D& pose,
            assigner::Pose2D& goal);
  bool isFrontier(const map2d::Map2D& map, int x, int y) const;

  assigner::RobotInterface& robots_;
  FrontierExplorerParams params_;
  std::vector<RobotState> state_;
  struct Queued {
    int index, x, y;  ///< a BFS cell: raster index and coordinates
  };
  std::vector<Queued> queue_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t generation_{0};
  bool done_{false};
};

}  // namespace tmrrt::sim
