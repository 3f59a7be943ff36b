// The RRT frontier detector of rrt_exploration / TM-RRT as an OMPL planner.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>
#include <Eigen/Core>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/ompl_frontier/state_space.h"

namespace tmrrt::ompl_frontier {

/// \brief RRT frontier detector (Umari & Mukhopadhyay, IROS 2017, DOI 10.1109/IROS.2017.8202319;
/// used by TM-RRT, Lau et al., IEEE RA-L 2022) as an ompl::base::Planner, laid out like OMPL's RRT.
///
/// Each iteration samples a point uniformly in the bounding box of the map's known cells grown by
/// `range` on each side (so that edges from the outermost nodes can reach the unknown beyond the
/// box; recomputed when the map or its revision changes), finds the nearest tree node (an
/// ompl::NearestNeighbors chosen by the parameter `nearest_neighbors`, by default the exact grid
/// NearestNeighborsGrid2D), steers towards the sample by at most
/// `range` [m] and classifies the edge with classifyMotion(): a Free edge adds the new node, a
/// Frontier edge yields a frontier point (centre of the first unknown cell; not added to the tree),
/// an Obstacle edge is discarded. Global mode keeps the tree; local mode clears it and re-roots it
/// at the robot pose (setRobotPose(), else the problem's first start state) after every detection.
///
/// Two ways to use it:
/// - Pipeline: construct with a map, setRobotPose(), then call detect(iterations) or detect(ptc)
///   every cycle; it returns the frontier points found in that call. setMap() swaps the map (from
///   any thread, also while detect()/solve() runs); the tree is kept as is: nodes that are no
///   longer free stay but only yield Obstacle edges (their own cell is the first one walked), so
///   they never produce wrong frontier points from occupied space.
/// - OMPL: solve(ptc) on a problem with a start state and (usually) a FrontierGoal. The first
///   frontier of each call whose edge has a free stretch before the unknown cell becomes an exact
///   solution path: root ... nearest node, then a point inside the last free cell before the
///   unknown cell (which satisfies a FrontierGoal). solve() returns after `max_frontiers` frontiers
///   in the call (0: only at the termination condition); takeFrontiers() returns the points.
///
/// Deterministic for a given seed (setSeed(); otherwise the seed comes from ompl::RNG's global
/// sequence, see ompl::RNG::setSeed). The map must not be modified while the planner holds it:
/// give it a new snapshot with setMap() instead.
class RRTFrontier : public ompl::base::Planner {
 public:
  /// PlannerData tag of frontier vertices (tree vertices have tag 0).
  static constexpr int kFrontierTag = 1;
  /// Frontier points kept for getPlannerData() (the oldest are dropped beyond this).
  static constexpr std::size_t kMaxRecordedFrontiers = 10000;

  /// OMPL constructor: `si` must use a RealVectorStateSpace(2) over the map's frame [m].
  RRTFrontier(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const map2d::Map2D> map);
  /// Stand-alone constructor: own SpaceInformation over the map's rectangle (raster checker).
  explicit RRTFrontier(std::shared_ptr<const map2d::Map2D> map);
  ~RRTFrontier() override;

  void setup() override;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // --- parameters (declared with declareParam) ---------------------------------------------------
  /// Maximum edge length eta [m]; finite and > 0 (default 1.0).
  void setRange(double range);
  double getRange() const { return range_; }
  /// Local mode: reset and re-root the tree after every detection (default false: global).
  void setLocal(bool local) { local_ = local; }
  bool getLocal() const { return local_; }
  /// Return from solve()/detect() after this many frontiers in the call; 0 = never (default 1).
  void setMaxFrontiers(unsigned int n) { max_frontiers_ = n; }
  unsigned int getMaxFrontiers() const { return max_frontiers_; }
  /// Nearest-neighbour structure of the tree: "grid" (NearestNeighborsGrid2D, default), "gnat"
  /// (ompl::NearestNeighborsGNATNoThreadSafety, what OMPL's planners pick), "sqrtapprox"
  /// (approximate) or "linear". The exact ones (grid, gnat, linear) grow the same tree for the same
  /// seed (they differ only in how they break exact ties, which uniform samples do not produce).
  /// A tree that exists moves into the new structure in its order of growth. Throws
  /// std::invalid_argument naming the parameter for any other name.
  void setNearestNeighbors(const std::string& name);
  const std::string& getNearestNeighbors() const { return nn_name_; }
  /// Seed of the planner's sampler.
  void setSeed(std::uint_fast32_t seed);

  // --- pipeline API --------------------------------------------------------------------------
  /// Swap in a new map snapshot; thread-safe, takes effect at the next iteration. Throws
  /// std::invalid_argument for a null map.
  void setMap(std::shared_ptr<const map2d::Map2D> map);
  /// The map used by the current (or next) iteration.
  std::shared_ptr<const map2d::Map2D> map() const;
  /// Robot position [m]: the root of the tree when it is (re)built. Call between detect() calls.
  void setRobotPose(const Eigen::Vector2d& position);
  /// Run `iterations` iterations (fewer if max_frontiers is reached); the frontier points found.
  std::vector<Eigen::Vector2d> detect(std::size_t iterations);
  /// Run until `ptc` (or max_frontiers); the frontier points found.
  std::vector<Eigen::Vector2d> detect(const ompl::base::PlannerTerminationCondition& ptc);
  /// Frontier points found by solve() since the last call (detect() returns its own directly).
  std::vector<Eigen::Vector2d> takeFrontiers();

  // --- progress (atomics; safe to read from another thread)
  // ---------------------------------------
  std::uint64_t frontierCount() const { return frontiers_total_.load(); }
  std::uint64_t iterationCount() const { return iterations_.load(); }
  std::size_t treeSize() const { return tree_size_.load(); }
  /// Time [s] spent in solve()/detect() since clear() until the first frontier; < 0 if none yet.
  double firstFrontierTime() const { return first_frontier_time_.load(); }
  /// Tree nodes [m] and edges (parent, child) [m], e.g. for drawing.
  std::vector<Eigen::Vector2d> treeNodes() const;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> treeEdges() const;
  /// The current root [m], if the tree exists.
  std::optional<Eigen::Vector2d> root() const;

 protected:
  /// \brief A tree node (like OMPL RRT's Motion); the state exists only once getPlannerData()
  /// asked for it, the position serves everything else.
  struct Motion {
    mutable ompl::base::State* state{nullptr};  ///< \brief allocated on demand
    Motion* parent{nullptr};
    Eigen::Vector2d pos{0., 0.};  ///< \brief [m]
  };
  /// \brief A detected frontier point, kept for getPlannerData().
  struct FrontierRecord {
    mutable ompl::base::State* state{nullptr};  ///< \brief allocated on demand
    Eigen::Vector2d pos{0., 0.};                ///< \brief [m]
    Motion* parent{nullptr};                    ///< \brief valid while `generation` is current
    std::uint64_t generation{0};                ///< \brief tree the parent belongs to
  };
  /// What stops a call and where its solutions go.
  struct Call;

  /// The structure named by parameter nearest_neighbors; nullptr for an unknown name.
  static std::shared_ptr<ompl::NearestNeighbors<Motion*>> makeNearestNeighbors(
      const std::string& name);
  void freeMemory();
  void freeTree();
  /// A new tree node at `pos` [m] (stored in motions_, added to nn_).
  Motion* addMotion(const Eigen::Vector2d& pos, Motion* parent);
  /// Remember a frontier point for getPlannerData() (the oldest beyond kMaxRecordedFrontiers go).
  void recordFrontier(const Eigen::Vector2d& pos, Motion* parent);
  /// Append the tree path root ... `last` and then `end` [m] to the problem as an exact solution.
  void addSolutionPath(const Motion* last, const Eigen::Vector2d& end);
  /// The state of a motion or record, allocated on first use.
  ompl::base::State* stateOf(const Motion* m) const;
  ompl::base::State* stateOf(const FrontierRecord& r) const;
  /// Pick up a pending map; recompute the sampling box when the map changed.
  void refreshMap();
  /// Root the tree if empty. False if no root is known.
  bool ensureRoot();
  /// One iteration; returns true when it produced a frontier.
  bool iterate(Call& call);
  double distanceFunction(const Motion* a, const Motion* b) const {
    return (a->pos - b->pos).norm();
  }
  template <class Stop>
  std::vector<Eigen::Vector2d> run(Stop&& stop, Call& call);

  std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;  ///< \brief the tree
  std::string nn_name_{"grid"};                          ///< \brief parameter nearest_neighbors
  std::deque<Motion> motions_;   ///< \brief the tree's nodes in order of growth
  std::uint64_t generation_{0};  ///< \brief incremented when the tree is reset
  Motion* root_{nullptr};
  std::shared_ptr<const map2d::Map2D> map_;  ///< \brief map of the running iteration
  std::uint64_t map_revision_{0};
  const map2d::Map2D* box_map_{nullptr};  ///< \brief map the sampling box belongs to
  std::optional<Box2> box_;               ///< \brief known bounding box [m]
  mutable std::mutex map_mutex_;          ///< \brief guards pending_map_
  std::shared_ptr<const map2d::Map2D> pending_map_;
  std::atomic<bool> map_pending_{false};
  std::optional<Eigen::Vector2d> robot_pose_;  ///< \brief [m]
  double range_{1.0};                          ///< \brief eta [m]
  bool local_{false};                          ///< \brief local (re-rooting) mode
  unsigned int max_frontiers_{1};              ///< \brief frontiers per call, 0 = unlimited
  ompl::RNG rng_;
  std::vector<FrontierRecord> records_;   ///< \brief ring of the latest frontier points
  std::size_t records_head_{0};           ///< \brief oldest record once the ring is full
  std::vector<Eigen::Vector2d> untaken_;  ///< \brief solve()'s frontier points
  std::atomic<std::uint64_t> frontiers_total_{0};
  std::atomic<std::uint64_t> iterations_{0};
  std::atomic<std::size_t> tree_size_{0};
  std::atomic<double> first_frontier_time_{-1.};
  double busy_time_{0.};  ///< \brief [s] in solve()/detect() since clear()
};

}  // namespace tmrrt::ompl_frontier
