// Global planner: A* on the costmap's planning grid, 8-connected, octile heuristic.
#pragma once

#include <cstdint>
#include <vector>

#include "tmrrt/sim/costmap.h"

namespace tmrrt::sim {

/// \brief A* over planning cells; the cost of a move is its length [cells] times the cost of the
/// cell entered; diagonal moves may not cut a lethal corner. The start cell may be lethal (a robot
/// pressed against an obstacle can still leave); a lethal goal has no path. The open list is a
/// 4-ary min-heap of 64-bit keys (f's float bits, then the cell index: the order (f, index) of a
/// comparison-based heap, so the expansions do not depend on the heap's layout). Buffers are reused
/// between calls (a generation stamp avoids clearing them).
class GridPlanner {
 public:
  /// Fills `path` with planning-cell indices from start to goal; false when no path exists.
  bool plan(const Costmap& costmap, int start, int goal, std::vector<int>& path);
  /// Cells expanded by the last plan() call.
  std::size_t expanded() const { return expanded_; }

 private:
  /// Per planning cell: cost so far and a stamp: generation << 4 | closed << 3 | the move (0-7)
  /// that reached the cell from its parent.
  struct NodeState {
    float g;
    std::uint32_t mark;
  };
  void push(std::uint64_t key);
  std::uint64_t pop();

  std::vector<NodeState> nodes_;
  std::uint32_t generation_{0};
  std::size_t expanded_{0};
  /// The heap, heap_size_ entries, followed by at least 4 sentinels (~0) so that a node's four
  /// children can be compared without bounds checks.
  std::vector<std::uint64_t> heap_;
  std::size_t heap_size_{0};
};

}  // namespace tmrrt::sim
