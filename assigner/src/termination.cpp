#include "tmrrt/assigner/termination.h"

#include <cmath>
#include <stdexcept>

namespace tmrrt::assigner {

Termination::Termination(double settle_time) {
  setSettleTime(settle_time);
}

void Termination::setSettleTime(double settle_time) {
  if (!std::isfinite(settle_time) || settle_time < 0.) {
    throw std::invalid_argument("Termination: settle_time must be finite and >= 0");
  }
  settle_time_ = settle_time;
}

bool Termination::update(double now, std::size_t valid_frontiers) {
  if (valid_frontiers > 0) {
    waiting_ = false;
    done_ = false;
    return done_;
  }
  if (!waiting_) {
    waiting_ = true;
    empty_since_ = now;
  }
  done_ = now - empty_since_ >= settle_time_;
  return done_;
}

void Termination::reset() {
  waiting_ = false;
  empty_since_ = 0.;
  done_ = false;
}

}  // namespace tmrrt::assigner
