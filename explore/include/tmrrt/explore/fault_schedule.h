// Fault schedules for simulated episodes (tmrrt_explore --faults SPEC).
//
// SPEC is a comma-separated list; robots are numbered from 1 as in /robot_1; times in simulated
// seconds:
//   drop:R@T        robot R dies at T: stops, and its pose, map and status stop arriving and its
//                   navigator disconnects, forever
//   mute:R@T1-T2    robot R's map and status (and pose) stop arriving from T1 to T2 while it keeps
//                   moving (a WiFi gap)
//   abort:R@T1-T2   robot R's navigator aborts every goal it has or gets from T1 to T2
//   slow:RxF        robot R drives at F times its speed limits for the whole episode (0 < F <= 1)
//   kidnap:R@T      robot R is carried to another free place at T; its localisation does not
//                   notice, so its map goes on with the old pose
// Malformed specs throw std::invalid_argument naming the item and what is wrong, and so do faults
// that could never happen (starting at or after the time limit) or contradict another one (two
// windows of one kind for one robot that overlap, a robot dropped or slowed twice).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tmrrt::sim {
class Simulation;
}

namespace tmrrt::explore {

enum class FaultKind { Drop, Mute, Abort, Slow, Kidnap };
const char* toString(FaultKind k);

/// \brief One fault of a schedule.
struct Fault {
  FaultKind kind{FaultKind::Drop};
  std::size_t robot{0};  ///< 0-based robot index (the spec numbers from 1)
  double start{0.};      ///< [s]
  double end{1e300};     ///< [s] (mute, abort); drop and kidnap last forever / are instant
  double factor{1.};     ///< slow: speed factor
  std::string text;      ///< the item as written
};

class FaultSchedule {
 public:
  std::vector<Fault> faults;

  /// Register step hooks on `sim` that switch the faults on and off at their times; notable
  /// events are appended to `log` ("t=120.0 s: drop robot_2").
  void install(sim::Simulation& sim, std::vector<std::string>& log) const;
};

/// Parse SPEC for a fleet of `robots` and episodes of at most `time_limit` [s]; "" gives an empty
/// schedule.
FaultSchedule parseFaultSchedule(const std::string& spec, std::size_t robots,
                                 double time_limit = 1e300);

}  // namespace tmrrt::explore
