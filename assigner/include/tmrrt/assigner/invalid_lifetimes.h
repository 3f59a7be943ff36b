// How long the entries of the invalid frontier list live (pipeline.invalid_ttl and
// pipeline.invalid_retries). Not in the paper, where the list only grows: a goal that failed for a
// while only (a robot in the doorway, a map still unresolved) may be tried again.
//
// A new entry lives invalid_ttl [s]. A spot (within `near` [m]) that is listed again after its
// entry expired is a retry: it lives twice as long as the last time, and after `retries` retries
// it stays listed for good. A spot that fails again while it is still listed (another robot had
// been sent there too) is no retry: the new entry ends with the listed one.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace tmrrt::assigner {

/// \brief Lifetimes of the entries of an invalid frontier list that is only appended to.
class InvalidLifetimes {
 public:
  /// `ttl` [s] (0 = every entry lives for good), `retries` >= 0, `near` [m].
  InvalidLifetimes(double ttl = 0., int retries = 1, double near = 0.5);

  /// Give a life to the entries appended to `list` since the last call (at `now` [s]), then remove
  /// from `list` the entries whose life has ended.
  void update(std::vector<Eigen::Vector2d>& list, double now);
  /// Entry i of the list as last updated will expire (false: listed for good).
  bool expires(std::size_t i) const;
  /// Forget every entry and every strike.
  void clear();

 private:
  double ttl_;
  int retries_;
  double near_;
  std::vector<double> since_;  ///< [s] when each entry was added
  std::vector<double> life_;   ///< [s] how long each entry lives (inf: for good)
  std::vector<std::pair<Eigen::Vector2d, int>> strikes_;  ///< spots and how often they were listed
};

}  // namespace tmrrt::assigner
