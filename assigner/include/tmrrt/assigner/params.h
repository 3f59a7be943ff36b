// Every parameter of the exploration decision logic (frontier filter, assignment strategies,
// termination), with the names and defaults of the TM-RRT paper (Lau et al., RA-L 2022) where it
// names them, and of the public reference code otherwise (see doc/assigner.md for the sources).
// Loaded from YAML (yaml-cpp); unknown keys, wrong types and out-of-range values are refused with
// a ParamError naming the key ("tmrrt.rp_dist").
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace tmrrt::assigner {

/// \brief A refused parameter: names the offending key (dotted path) and, when loaded from a file,
/// the file.
class ParamError : public std::invalid_argument {
 public:
  ParamError(const std::string& key, const std::string& message, const std::string& file = "");
  const std::string& key() const { return key_; }
  const std::string& file() const { return file_; }
  /// What is wrong, without the file and key prefix of what().
  const std::string& message() const { return message_; }

 private:
  std::string key_;
  std::string file_;
  std::string message_;
};

/// Refuse a mapping that gives a key twice (yaml-cpp keeps both and reads the first, so the second
/// would be silently ignored or defeat an override): ParamError naming the dotted key and both
/// lines of `yaml`; `file` goes into the error. Also refuses text that is not valid YAML.
void checkUniqueKeys(const std::string& yaml, const std::string& file = "");
/// The text of a configuration file. Throws ParamError (key "") when `path` is not a regular file
/// (a folder, /dev/null) or cannot be read.
std::string readConfigFile(const std::string& path);

/// Navigation cost C of a frontier: straight line (the paper's heuristic) or the shortest path
/// through free cells of the cleaned merged map (8-connected grid Dijkstra).
enum class CostMode { Euclidean, Path };
/// When TM-RRT may give a busy robot a new goal (Algorithm 2's skip_Assign).
///  - Paper: as printed and described in the text: only when the robot is very close to its goal
///    (d <= interrupt_near_factor * h_rad) or very far from it (d > interrupt_far_factor *
///    rp_dist), and not within non_interrupt_time of the assignment.
///  - Code (the default): what the authors' public assigner.py does: a busy robot keeps its goal
///    when h_rad <= d <= 1.5 rp_dist, and also when d < h_rad once non_interrupt_time has passed
///    (so a near robot can only be re-assigned right after it got its goal); a new goal for a busy
///    robot must lie within 2 h_rad of its current goal. The printed rule re-targets robots 4.5 m
///    before their goal, beyond the LiDAR's 3.5 m: on generated layouts and on map_c they shuttle
///    between frontiers they never see and the runs hit the time cap below 99 %.
enum class Interruption { Paper, Code };
/// When TM-RRT's temporal memory refuses a frontier.
///  - Paper: the goal histories and the invalid list only grow (Algorithm 2 and the public code):
///    a frontier once given to a robot, or once timed out or aborted, is refused for the rest of
///    the episode, so the exploration can end before the building is explored.
///  - Fallback (not in the paper nor the public code): the histories refuse candidates as in the
///    paper, but an idle robot whose every candidate they refuse takes the best one that is not on
///    the invalid list and not another robot's current goal, and the invalid entries the strategy
///    adds expire as pipeline.invalid_ttl says. Only the invalid list can close a frontier, so the
///    system is not done while a frontier the memory merely holds off is left.
enum class TmrrtMemory { Paper, Fallback };
/// Kernel of the mean-shift clustering of detected points.
enum class MeanShiftKernel { Flat, Gaussian };
/// How Burgard et al.'s utility of targets near an assigned target is reduced.
enum class UtilityDiscount { Subtract, Multiply };
/// Initial utility of a target in Burgard et al.'s assignment.
enum class UtilityInit { One, InfoGain };

/// \brief TM-RRT assigner (Eqs. 1-4, Algorithms 1-2 of the paper).
struct TmrrtParams {
  double lambda{3.0};    ///< λ, weight of I·f (public code: info_multiplier) [1/m]
  double rp_dist{18.0};  ///< relative-position distance of f (paper, simulation) [m]
  double h_rad{3.0};     ///< hysteresis radius (public code: hysteresis_radius) [m]
  double h_gain{3.0};    ///< hysteresis gain, > 1 (paper, simulation: h = 3)
  double t_pm{8.0};      ///< adaptive duration, time per metre (paper's "k = 8") [s/m]
  double z{10.0};        ///< distance above which the duration stops growing [m]
  /// Distance below which the duration is t_pm alone [m]; unset = h_rad as printed in Eq. 4
  /// (the public code hard-codes 1 m).
  std::optional<double> duration_min_distance;
  double own_history_radius{0.1};     ///< refuse a goal this close to the robot's own history [m]
  double other_history_radius{0.3};   ///< ... to any goal of another robot's history [m]
  double interrupt_near_factor{1.5};  ///< busy robot interruptible when d < factor * h_rad
  double interrupt_far_factor{1.5};   ///< ... or when d > factor * rp_dist
  /// A busy robot is not interruptible for this long after its goal was sent [s] (public code;
  /// not in the paper; 0 disables).
  double non_interrupt_time{1.2};
  Interruption interruption{Interruption::Code};
  TmrrtMemory memory{TmrrtMemory::Fallback};

  /// The lower bound of Eq. 4's middle branch [m].
  double durationMinDistance() const { return duration_min_distance.value_or(h_rad); }
};

/// \brief rrt_exploration's assigner (Umari & Mukhopadhyay 2017), defaults of its code.
struct RrtParams {
  double info_multiplier{3.0};         ///< [1/m]
  double hysteresis_radius{3.0};       ///< [m]
  double hysteresis_gain{2.0};         ///< [-]
  double delay_after_assignment{0.5};  ///< wait after each assignment [s]
};

/// \brief explore_lite (Hörner) run independently on every robot; defaults of explore_lite.
struct GreedyParams {
  double potential_scale{3.0};     ///< weight of the distance to the frontier [1/m]
  double gain_scale{1.0};          ///< weight of the frontier size [1/m]
  double min_frontier_size{0.75};  ///< smallest frontier kept [m]
  double progress_timeout{30.0};   ///< blacklist the goal after this long without progress [s]
  double planner_frequency{1.0};   ///< replanning rate per robot [Hz]
};

/// \brief Burgard et al. 2005, "Coordinated multi-robot exploration" (IEEE T-RO 21(3)).
struct UtilityParams {
  double beta{0.1};       ///< trade-off of cost against utility [1/m]
  double max_range{3.5};  ///< sensor (visibility) range of P(d) = 1 - d / max_range [m]
  UtilityInit initial_utility{UtilityInit::One};
  UtilityDiscount discount{UtilityDiscount::Subtract};
};

/// Where the coordinated strategy takes its targets from.
enum class CoordinatedFrontiers {
  Exhaustive,  ///< every frontier cluster of the cleaned merged map, cut into segments
  Detected,    ///< the frontier filter's centres (the RRT detectors' points, clustered)
};
/// How the coordinated strategy decides.
enum class CoordinatedAssignment {
  Joint,        ///< all robots together: best pair first, utility near it discounted
  Independent,  ///< each robot its own best target (no discount, no exclusivity)
  MinPos,       ///< Bautin et al. 2012: each robot where it ranks best by path cost among robots
};
/// Gain of a coordinated target.
enum class CoordinatedGain {
  Visible,  ///< unknown area a LiDAR at the target would see (ray cast on the cleaned map)
  Disc,     ///< unknown area in a disc of sensor_range
};

/// \brief The project's coordinated strategy (doc/assigner.md, "coordinated").
struct CoordinatedParams {
  double replan_period{1.0};      ///< full re-assignment of every robot [s] (> 0)
  double gain_weight{1.0};        ///< utility of a m^2 of unknown against a metre of path [m/m^2]
  double switch_margin{3.0};      ///< a busy robot changes target only for this much more [m]; >= 0
  double sensor_range{3.5};       ///< LiDAR range of the gain and the discount [m] (> 0)
  double segment_length{2.0};     ///< frontier clusters are cut into squares of this side [m] (> 0)
  double progress_timeout{30.0};  ///< no shorter path to the goal for this long: invalid [s] (> 0)
  double min_frontier_size{0.75};  ///< smaller frontier clusters are no targets [m] (explore_lite)
  double min_gain{0.1};  ///< targets seeing less unknown area are not targets [m^2] (>= 0)
  CostMode cost{CostMode::Path};
  CoordinatedGain gain{CoordinatedGain::Visible};
  CoordinatedAssignment assignment{CoordinatedAssignment::MinPos};
  CoordinatedFrontiers frontiers{CoordinatedFrontiers::Exhaustive};
};

/// \brief Frontier filter: mean-shift clustering and the drop rules.
struct FilterParams {
  double bandwidth{0.3};  ///< mean-shift bandwidth [m]
  MeanShiftKernel kernel{MeanShiftKernel::Flat};
  double gain_radius{0.5};  ///< radius of the filter's info-gain test [m] (ref: 0.5 * 1.0)
  double min_info_gain{
      0.2};  ///< drop a centre whose unknown area within gain_radius is below [m^2]
  double inflation_radius{0.25};  ///< drop a centre within this distance of an occupied cell [m]
  double window_radius{0.3};  ///< explored = no unknown cell within; isolated = no free cell [m]
};

/// \brief The RRT frontier detectors (steering step, OMPL's "range").
struct DetectorParams {
  double global_eta{1.2};  ///< [m] (TM-RRT 3-robot launch)
  double local_eta{1.2};   ///< [m]
};

/// \brief Everything the exploration decision logic reads.
struct ExplorationParams {
  std::string strategy{"tmrrt"};  ///< tmrrt | rrt | greedy | utility | coordinated
  double cycle_rate{20.0};        ///< decision cycles per second [Hz] (TM-RRT 3-robot launch)
  double info_radius{1.0};        ///< radius of the information gain I [m]
  CostMode cost_mode{CostMode::Euclidean};
  double invalid_distance{0.5};  ///< a point this close to an invalid point is invalid [m]
  double settle_time{10.0};      ///< done after this long without a valid frontier [s]
  TmrrtParams tmrrt;
  RrtParams rrt;
  GreedyParams greedy;
  UtilityParams utility;
  CoordinatedParams coordinated;
  FilterParams filter;
  DetectorParams detector;

  /// Throws ParamError naming the first out-of-range key.
  void validate() const;
};

/// Parse YAML text (all keys optional; missing ones keep their defaults). Throws ParamError naming
/// the key on an unknown key, a wrong type or an out-of-range value; `file` goes into the error.
ExplorationParams paramsFromYamlString(const std::string& yaml, const std::string& file = "");
/// Load a YAML file. Throws ParamError (with key "" when the file is not a regular file or cannot
/// be read or parsed).
ExplorationParams loadParams(const std::string& path);
/// Every parameter as YAML text (loads back to the same values).
std::string toYamlString(const ExplorationParams& params);

const char* toString(CostMode m);
const char* toString(Interruption i);
const char* toString(TmrrtMemory m);
const char* toString(CoordinatedFrontiers f);
const char* toString(CoordinatedAssignment a);
const char* toString(CoordinatedGain g);
const char* toString(MeanShiftKernel k);
const char* toString(UtilityDiscount d);
const char* toString(UtilityInit u);

}  // namespace tmrrt::assigner
