// When the exploration is done: no valid frontier for a settle time.
#pragma once

#include <cstddef>

namespace tmrrt::assigner {

/// \brief Declares the exploration done once no valid frontier has been seen for settle_time [s]
/// of the caller's clock. A frontier appearing again restarts the wait.
class Termination {
 public:
  Termination() = default;
  /// Throws std::invalid_argument for a negative or non-finite settle time.
  explicit Termination(double settle_time);
  void setSettleTime(double settle_time);
  /// Report the number of valid frontiers at `now` [s]; returns done().
  bool update(double now, std::size_t valid_frontiers);
  bool done() const { return done_; }
  /// Waiting: no frontier at the last update.
  bool waiting() const { return waiting_; }
  /// When the frontiers ran out (the start of the current wait) [s]; valid while waiting().
  double emptySince() const { return empty_since_; }
  void reset();

 private:
  double settle_time_{10.0};  ///< [s]
  double empty_since_{0.};    ///< [s]
  bool waiting_{false};
  bool done_{false};
};

}  // namespace tmrrt::assigner
