// Global planner: A* on the costmap's planning grid, 8-connected, octile heuristic.
#pragma once

#include <cstdint>
#include <vector>

#include "tmrrt/sim/costmap.h"

namespace tmrrt::sim {

/// \brief A* over planning cells; the cost of a move is its length [cells] times the cost of the
/// cell entered; diagonal moves may not cut a lethal corner. The start cell may be lethal (a robot
/// pressed against an obstacle can still leave); a lethal goal has no path.
///
/// Costs are summed exactly, in fixed point at 1 / kCostScale = 2^-23 (the resolution of the float
/// cost model: a straight move into a cell of cost c costs c * 2^23, a diagonal one
/// round(c * sqrt2f * 2^23) with sqrt2f = 1.41421356f, exact for integer costs), and the octile
/// heuristic 2^23 * max(dx, dy) + floor((sqrt2f - 1) * 2^23) * min(dx, dy) is consistent with them.
/// Exact sums make paths of equal cost tie exactly, so A* expands the cells with f below the
/// optimum and few at it (summed in float, rounding noise of a few ulps made it expand most of the
/// plateau of optimal paths too: 2838 instead of 618 cells per plan on 3_map_b). Should f not fit
/// in the 64-bit key beside the cell index, the search is repeated at 1/8 of the scale. The open
/// list is a 4-ary min-heap of keys (f, then the cell index). Buffers are reused between calls (a
/// generation stamp avoids clearing them).
///
/// Unreachable targets are proven so from their side: once a search has expanded kProofStart
/// cells, a breadth-first flood of the cells that can reach the target grows beside it (one flood
/// step per kProofRatio expansions). Should that flood run out without meeting the start, the
/// target lies in another component and the search stops with the answer a full search gives
/// (no path; a lethal target needs no flood). A target in a small pocket then costs about
/// kProofStart expansions instead of the start's whole component (35 k cells on map_b). The
/// substitute of plan_tolerance is found without the start's closed component: the candidates
/// near the goal, in the order the full search's rule takes them, are searched in turn, skipping
/// those proven cut off. The paths, and whether a failed plan closed fewer than kProofStart
/// cells, are those of the search without the proof (setProofs(false)).
///
/// Reuse: a successful search's path is A*'s answer from each of its cells to the same target
/// while none of the costs that search read changed (the search from its start would run the same;
/// with a consistent heuristic and ties broken by (f, index), a cell's parent is its optimal
/// predecessor of least key, and for the cells after a path cell c those are the same in the
/// search from c). A robot following its path and replanning (1 Hz) while the map around the
/// search stays the same gets that path's rest instead of a new search (setReuse(false): off).
class GridPlanner {
 public:
  static constexpr std::uint64_t kCostScale = std::uint64_t{1} << 23;
  /// Expansions before the target-side flood starts (at least the navigator's pocket size).
  static constexpr std::size_t kProofStart = 2048;
  /// Forward expansions per flood step once the flood runs.
  static constexpr std::size_t kProofRatio = 4;

  /// Fills `path` with planning-cell indices from start to goal; false when no path exists.
  /// With `tolerance` > 0 [planning cells] and the goal unreachable (lethal, or not connected to
  /// the start), plans to the reachable cell nearest to the goal within `tolerance` instead, as
  /// navfn's default_tolerance does; the path's last cell is then that cell.
  bool plan(const Costmap& costmap, int start, int goal, std::vector<int>& path,
            double tolerance = 0.);
  /// Cells expanded by the last plan() call (the target-side flood's steps not counted).
  std::size_t expanded() const { return expanded_; }
  /// Use the target-side proof (default on; off gives the plain search, for tests).
  void setProofs(bool on) { proofs_ = on; }
  /// Reuse the last successful search's path (default on; off gives the plain search, for tests).
  void setReuse(bool on) {
    reuse_ = on;
    reuse_valid_ = false;
  }
  /// Searches answered by the last successful search's path so far.
  std::size_t reused() const { return reused_; }

 private:
  /// Per planning cell: cost so far and a stamp: generation << 4 | closed << 3 | the move (0-7)
  /// that reached the cell from its parent.
  struct NodeState {
    std::uint64_t g;
    std::uint32_t mark;
  };
  /// One A* search at fixed-point `scale`: 1 found, 0 no path, -1 a cost sum overflowed.
  int search(const Costmap& costmap, int start, int goal, std::uint64_t scale,
             std::vector<int>& path);
  /// The non-lethal cell with a known-free map cell nearest to `goal` within `tolerance` [cells].
  int nearestKnownFree(const Costmap& costmap, int goal, double tolerance) const;
  /// After a failed search from `start`: plan to the cell it closed nearest to `goal` within
  /// `tolerance` [cells] (false if none).
  bool toNearestReached(const Costmap& costmap, int start, int goal, double tolerance,
                        std::uint64_t scale, std::vector<int>& path);
  /// The cell closed by the last search nearest to `goal` within `tolerance` [cells], or -1.
  int nearestReached(const Costmap& costmap, int goal, double tolerance) const;
  /// toNearestReached after a search stopped by the proof (its closed set is not the component).
  bool toNearestReachedProven(const Costmap& costmap, int start, int goal, double tolerance,
                              std::uint64_t scale, std::vector<int>& path);
  /// Grow the target-side flood of the current search up to `steps` popped cells in all: 1 the
  /// flood ran out without meeting `start`, 2 it met the start, 0 budget used up.
  int flood(const Costmap& costmap, int start, std::size_t steps);
  /// No cost sum of a full search at `scale` could overflow the key (so a proof gives its answer).
  bool sumsFit(const Costmap& costmap, std::uint64_t scale, std::uint64_t key_max) const;
  /// The last successful search's path from `start` on (into `path`) when it is A*'s answer from
  /// there: `start` is on it, the target and scale are the same and every cost it read is
  /// unchanged.
  bool reusable(const Costmap& costmap, int start, int goal, std::uint64_t scale,
                std::uint64_t key_max, std::vector<int>& path) const;
  /// Keep the successful search just made (its path, the cells it read and their costs).
  void keepForReuse(const Costmap& costmap, int goal, std::uint64_t scale, std::uint64_t cost,
                    const std::vector<int>& path);
  /// Is cell `i` in the target-side flood of the last search?
  bool flooded(int i) const { return flood_mark_[static_cast<std::size_t>(i)] == generation_; }
  void push(std::uint64_t key);
  std::uint64_t pop();

  std::vector<NodeState> nodes_;
  std::uint32_t generation_{0};
  std::size_t expanded_{0};
  /// The heap, heap_size_ entries, followed by at least 4 sentinels (~0) so that a node's four
  /// children can be compared without bounds checks.
  std::vector<std::uint64_t> heap_;
  std::size_t heap_size_{0};
  bool proofs_{true};
  bool proven_{false};  ///< the last search stopped by the proof (no path, closed set partial)
  std::vector<std::uint32_t>
      flood_mark_;  ///< generation_ of the search whose flood reached the cell
  std::vector<int> flood_queue_;
  std::size_t flood_head_{0};
  // Reuse (see the class comment): the last successful search, the cells it read and their costs.
  bool reuse_{true};
  bool reuse_valid_{false};
  int reuse_goal_{-1};
  int reuse_w_{0}, reuse_h_{0};                   ///< its planning grid's size
  std::uint64_t reuse_scale_{0}, reuse_cost_{0};  ///< its scale and the path's cost (fixed point)
  std::vector<int> reuse_path_;
  std::vector<int> reuse_closed_;   ///< the cells it expanded (as closed_list_)
  std::vector<float> reuse_costs_;  ///< the costs of the 3 x 3 cells around each of them
  /// Cells the current search expanded, the goal excepted: interior cells as they are, cells on
  /// the grid's border as ~index.
  std::vector<int> closed_list_;
  std::size_t reused_{0};
};

}  // namespace tmrrt::sim
