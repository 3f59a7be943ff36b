// The goal-assignment interface shared by every strategy (tmrrt, rrt, greedy, utility): what a
// strategy sees each cycle (AssignmentInput), what it decides (Decision), and the base class the
// exploration pipeline and the pluginlib wrappers drive. ROS-free; time is the caller's clock.
//
// One decision cycle (what AssignmentStrategy::step does):
//   1. monitor(input): per-robot checks of running goals (timeouts, navigator failures).
//   2. the monitor's decisions are applied to the input (applyDecisions): robots released, points
//      added to the invalid list.
//   3. assign(input): new goals.
// The pipeline then executes the decisions on the robots (RobotInterface::sendGoal / cancelGoal,
// goals converted from the world frame to each robot's map frame) and keeps the RobotState
// bookkeeping of the next cycle the way applyDecisions does.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/frontier_filter.h"
#include "tmrrt/assigner/params.h"
#include "tmrrt/assigner/robot_interface.h"
#include "tmrrt/map2d/map2d.h"

namespace tmrrt::assigner {

/// \brief One robot as the assigner sees it. Positions in the world frame (the merged map's).
struct RobotState {
  std::string name;
  Pose2D pose;                            ///< current pose [m, rad], world frame
  bool has_pose{true};                    ///< false: no pose available; the robot is skipped
  GoalStatus status{GoalStatus::NoGoal};  ///< navigator status (RobotInterface::goalStatus)
  double status_stamp{-1.};               ///< when the status was reported [s]
  bool has_goal{false};                   ///< an assignment is open (sent, not released)
  Eigen::Vector2d goal{0., 0.};           ///< the open assignment's goal [m], world frame
  double goal_start{-1.};                 ///< t_gs, when the goal was sent [s]
  /// t_ge, when the goal is due [s]; +inf for strategies without timeouts.
  double goal_deadline{std::numeric_limits<double>::infinity()};
  /// Optional: the robot's own map expressed in the world frame (greedy uses it when given).
  std::shared_ptr<const map2d::Map2D> own_map;

  Eigen::Vector2d position() const { return {pose.x, pose.y}; }
  /// The status was reported for the open goal (not a stale status from before it was sent).
  bool statusIsCurrent() const { return has_goal && status_stamp >= goal_start; }
  /// Working on the open goal: navigator PENDING/ACTIVE (or cancelling), or no status since it was
  /// sent yet (the navigator has not answered).
  bool busy() const { return has_goal && (!statusIsCurrent() || isBusy(status)); }
  /// The open goal ended in a navigator failure (ABORTED, REJECTED, LOST).
  bool failed() const { return statusIsCurrent() && isFailure(status); }
};

/// \brief Everything a strategy sees in one cycle.
struct AssignmentInput {
  double now{0.};                           ///< [s], the interface clock
  std::vector<RobotState> robots;           ///< index = robot index of the RobotInterface
  std::vector<Frontier> frontiers;          ///< the filter's output (centres with I)
  std::shared_ptr<const map2d::Map2D> map;  ///< the cleaned merged map (world frame)
  std::vector<Eigen::Vector2d> invalid;     ///< the invalid frontier list [m]
  std::mt19937* rng{nullptr};  ///< seeded by the caller; strategies draw from it (never null)
};

/// \brief Why a decision was taken (for logs and episode counters).
enum class DecisionReason {
  Assigned,          ///< a new goal
  Reassigned,        ///< a busy robot's goal replaced (interruption)
  Timeout,           ///< now >= t_ge (tmrrt), or no progress for progress_timeout (greedy)
  NavigatorFailure,  ///< navigator reported ABORTED / REJECTED / LOST
  NoFrontier,        ///< nothing left to explore for this robot (greedy)
  ReachedUnseen,     ///< the goal was reached and its frontier is still there (coordinated)
};
const char* toString(DecisionReason r);

/// \brief One decision of a strategy.
struct Decision {
  enum class Type {
    SendGoal,     ///< send `point` to `robot`; due at `deadline` (t_ge) [s]
    Cancel,       ///< release `robot`'s open goal; cancel the navigator if it is still busy
    MarkInvalid,  ///< add `point` to the shared invalid frontier list
  };
  Type type{Type::SendGoal};
  std::size_t robot{0};
  Eigen::Vector2d point{0., 0.};
  double deadline{std::numeric_limits<double>::infinity()};
  DecisionReason reason{DecisionReason::Assigned};

  static Decision sendGoal(std::size_t robot, const Eigen::Vector2d& point, double deadline,
                           DecisionReason reason = DecisionReason::Assigned);
  static Decision cancel(std::size_t robot, DecisionReason reason);
  static Decision markInvalid(std::size_t robot, const Eigen::Vector2d& point,
                              DecisionReason reason);
};

/// Update `input` as executing `decisions` would: SendGoal opens the goal (has_goal, goal,
/// goal_start = input.now, goal_deadline), Cancel closes it, MarkInvalid appends to the invalid
/// list. Throws std::out_of_range for a robot index outside input.robots.
void applyDecisions(AssignmentInput& input, const std::vector<Decision>& decisions);

/// Throws std::invalid_argument naming the field on a null rng, a non-finite pose, goal, frontier
/// or invalid point, or a negative info gain (what every strategy checks before deciding).
void validateInput(const AssignmentInput& input);

/// \brief Base class of the goal-assignment strategies. Default constructible (pluginlib); call
/// configure() before use. A strategy keeps per-episode memory (histories, blacklists, timers):
/// reset() forgets it. Robots are identified by their index in AssignmentInput::robots, which must
/// stay the same across cycles.
class AssignmentStrategy {
 public:
  virtual ~AssignmentStrategy() = default;
  /// The registry name ("tmrrt", "rrt", "greedy", "utility").
  virtual std::string name() const = 0;
  /// Read the parameters (validated; throws ParamError naming the key).
  virtual void configure(const ExplorationParams& params) = 0;
  /// Forget the memory of the episode.
  virtual void reset() {}
  /// Per-cycle checks of running goals (Algorithm 1 for tmrrt). Default: none.
  virtual std::vector<Decision> monitor(const AssignmentInput& input);
  /// New goals for this cycle.
  virtual std::vector<Decision> assign(const AssignmentInput& input) = 0;

  /// How many frontiers this strategy could still assign (for Termination). Default:
  /// input.frontiers.size(); tmrrt leaves out those its memory checks refuse for every robot,
  /// greedy reports its own frontier search.
  virtual std::size_t openFrontiers(const AssignmentInput& input) const;

  /// Does it read input.frontiers (the detectors' points through the filter)? A strategy that finds
  /// its targets in the map itself says false, and the pipeline runs no detector for it.
  virtual bool usesDetectedFrontiers() const { return true; }

  /// Do the entries this strategy adds to the invalid list expire as pipeline.invalid_ttl says?
  /// (false: they stay for good whatever the pipeline's setting, as in TM-RRT's published rules).
  virtual bool invalidEntriesExpire() const { return true; }

  /// Would this strategy take a frontier at `p` [m, world] once its invalid entry there expires?
  /// nullopt: the pipeline asks the frontier filter's gain test (the strategies that read
  /// input.frontiers); a strategy with targets of its own answers from them.
  virtual std::optional<bool> frontierAt(const Eigen::Vector2d& p) const {
    (void)p;
    return std::nullopt;
  }

  /// The pipeline lost robot `robot` (no fresh pose, no navigator) while it held `goal` [m, world]:
  /// forget that goal in the strategy's memory so that the other robots may take it. Default: none.
  virtual void releaseRobot(std::size_t robot, const Eigen::Vector2d& goal) {
    (void)robot;
    (void)goal;
  }

  /// monitor -> applyDecisions -> assign -> applyDecisions on `input`; returns all decisions in
  /// order. Throws std::invalid_argument if input.rng is null.
  std::vector<Decision> step(AssignmentInput& input);
};

}  // namespace tmrrt::assigner
