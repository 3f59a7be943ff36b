// Mean-shift clustering of 2D points (Cheng 1995), as scikit-learn's MeanShift that the reference
// filters call: every point seeds a mode search; a seed moves to the (weighted) mean of the points
// within the bandwidth until it moves less than 1e-3 * bandwidth (at most 300 iterations); modes
// are ranked by the number of points within the bandwidth and a mode within the bandwidth of a
// better one is dropped. Deterministic: neighbours are summed in index order and ties broken by
// index.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/params.h"

namespace tmrrt::assigner {

/// \brief One cluster: its mode [m] and the number of input points within the bandwidth of it.
struct Cluster {
  Eigen::Vector2d centre;
  std::size_t support{0};
};

/// Cluster the points. Flat kernel: plain mean of the points within `bandwidth`; Gaussian kernel:
/// weights exp(-d^2 / (2 bandwidth^2)) over the points within 3 * bandwidth. Clusters come sorted
/// by support (descending). Throws std::invalid_argument for a non-positive bandwidth or a
/// non-finite point.
std::vector<Cluster> meanShift(const std::vector<Eigen::Vector2d>& points, double bandwidth,
                               MeanShiftKernel kernel = MeanShiftKernel::Flat);

}  // namespace tmrrt::assigner
