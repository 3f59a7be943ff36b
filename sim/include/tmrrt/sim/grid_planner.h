// Global planner: A* on the costmap's planning grid, 8-connected, octile heuristic.
#pragma once

#include <cstdint>
#include <vector>

#include "tmrrt/sim/costmap.h"

namespace tmrrt::sim {

/// \brief A* over planning cells; the cost of a move is its length [cells] times the cost of the
/// cell entered; diagonal moves may not cut a lethal corner. The start cell may be lethal (a robot
/// pressed against an obstacle can still leave); a lethal goal has no path. Buffers are reused
/// between calls (a generation stamp avoids clearing them).
class GridPlanner {
 public:
  /// Fills `path` with planning-cell indices from start to goal; false when no path exists.
  bool plan(const Costmap& costmap, int start, int goal, std::vector<int>& path);
  /// Cells expanded by the last plan() call.
  std::size_t expanded() const { return expanded_; }

 private:
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<std::uint32_t> seen_, closed_;
  std::uint32_t generation_{0};
  std::size_t expanded_{0};
  struct Node {
    float f;
    int index;
    bool operator<(const Node& o) const { return f > o.f || (f == o.f && index > o.index); }
  };
  std::vector<Node> heap_;
};

}  // namespace tmrrt::sim
