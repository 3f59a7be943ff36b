#include "tmrrt/assigner/invalid_lifetimes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmrrt::assigner {

namespace {
constexpr double kForever = std::numeric_limits<double>::infinity();
}

InvalidLifetimes::InvalidLifetimes(double ttl, int retries, double near)
    : ttl_(ttl), retries_(retries), near_(near) {}

void InvalidLifetimes::update(std::vector<Eigen::Vector2d>& list, double now) {
  for (std::size_t i = since_.size(); i < list.size(); ++i) {
    double life = kForever;
    if (ttl_ > 0.) {
      bool listed = false;
      double listed_until = -kForever;  // [s]
      for (std::size_t j = 0; j < i; ++j)
        if ((list[j] - list[i]).norm() <= near_) {
          listed = true;
          listed_until = std::max(listed_until, since_[j] + life_[j]);
        }
      if (listed) {
        life = listed_until - now;
      } else {
        auto spot = std::find_if(strikes_.begin(), strikes_.end(), [&](const auto& s) {
          return (s.first - list[i]).norm() <= near_;
        });
        const int strikes = spot == strikes_.end() ? 1 : ++spot->second;
        if (spot == strikes_.end()) strikes_.emplace_back(list[i], 1);
        if (strikes <= retries_ + 1) life = std::ldexp(ttl_, strikes - 1);
      }
    }
    since_.push_back(now);
    life_.push_back(life);
  }
  if (ttl_ <= 0.) return;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (now - since_[i] > life_[i]) continue;
    list[kept] = list[i];
    since_[kept] = since_[i];
    life_[kept] = life_[i];
    ++kept;
  }
  list.resize(kept);
  since_.resize(kept);
  life_.resize(kept);
}

bool InvalidLifetimes::expires(std::size_t i) const {
  return i < life_.size() && std::isfinite(life_[i]);
}

void InvalidLifetimes::clear() {
  since_.clear();
  life_.clear();
  strikes_.clear();
}

}  // namespace tmrrt::assigner
