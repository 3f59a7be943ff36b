#include "tmrrt/assigner/mean_shift.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <iostream>  // NearestNeighborsGNATNoThreadSafety.h uses std::cout without including it

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

namespace tmrrt::assigner {

namespace {

constexpr std::size_t kQuery = std::numeric_limits<std::size_t>::max();

/// Radius queries over the input points with OMPL's GNAT (exact); elements are point indices and
/// kQuery stands for the current query location.
class PointIndex {
 public:
  explicit PointIndex(const std::vector<Eigen::Vector2d>& points) : points_(points) {
    nn_.setDistanceFunction(
        [this](std::size_t a, std::size_t b) { return (at(a) - at(b)).norm(); });
    std::vector<std::size_t> all(points.size());
    std::iota(all.begin(), all.end(), 0);
    nn_.add(all);
  }
  /// Indices of the points within `radius` of q, in increasing index order.
  void within(const Eigen::Vector2d& q, double radius, std::vector<std::size_t>& out) {
    query_ = q;
    nn_.nearestR(kQuery, radius, out);
    std::sort(out.begin(), out.end());
  }

 private:
  const Eigen::Vector2d& at(std::size_t i) const { return i == kQuery ? query_ : points_[i]; }

  const std::vector<Eigen::Vector2d>& points_;
  Eigen::Vector2d query_{0., 0.};
  ompl::NearestNeighborsGNATNoThreadSafety<std::size_t> nn_;
};

}  // namespace

std::vector<Cluster> meanShift(const std::vector<Eigen::Vector2d>& points, double bandwidth,
                               MeanShiftKernel kernel) {
  if (!(bandwidth > 0.) || !std::isfinite(bandwidth)) {
    throw std::invalid_argument("meanShift: bandwidth must be positive and finite");
  }
  for (const auto& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("meanShift: non-finite point");
  }
  if (points.empty()) return {};
  if (points.size() == 1) return {{points.front(), 1}};

  PointIndex index(points);
  const double window = kernel == MeanShiftKernel::Gaussian ? 3. * bandwidth : bandwidth;
  const double stop = 1e-3 * bandwidth;
  constexpr int kMaxIterations = 300;
  std::vector<std::size_t> nbh;

  // Mode search from every point.
  std::vector<Cluster> modes;
  modes.reserve(points.size());
  for (const auto& seed : points) {
    Eigen::Vector2d m = seed;
    for (int it = 0; it < kMaxIterations; ++it) {
      index.within(m, window, nbh);
      if (nbh.empty()) break;
      Eigen::Vector2d sum(0., 0.);
      double weight = 0.;
      for (std::size_t i : nbh) {
        const double w =
            kernel == MeanShiftKernel::Gaussian
                ? std::exp(-(points[i] - m).squaredNorm() / (2. * bandwidth * bandwidth))
                : 1.;
        sum += w * points[i];
        weight += w;
      }
      const Eigen::Vector2d next = sum / weight;
      const bool converged = (next - m).norm() < stop;
      m = next;
      if (converged) break;
    }
    index.within(m, bandwidth, nbh);
    modes.push_back({m, nbh.size()});
  }

  // Rank by support (ties: lexicographic position, then seed order) and suppress near-duplicates.
  std::vector<std::size_t> order(modes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (modes[a].support != modes[b].support) return modes[a].support > modes[b].support;
    if (modes[a].centre.x() != modes[b].centre.x())
      return modes[a].centre.x() < modes[b].centre.x();
    return modes[a].centre.y() < modes[b].centre.y();
  });
  std::vector<Cluster> out;
  for (std::size_t k : order) {
    bool duplicate = false;
    for (const auto& c : out) {
      if ((c.centre - modes[k].centre).norm() <= bandwidth) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) out.push_back(modes[k]);
  }
  return out;
}

}  // namespace tmrrt::assigner
