// The paper's map post-processing (Lau et al. 2022, Sec. IV): a morphological opening of the free
// cells that turns thin spurious free regions (LiDAR leaks through walls, drift) into unknown.
//
// What the defaults (6 iterations, 3 x 3 ellipse = 4-connected cross) remove: the opening keeps a
// free cell only if a diamond |dx| + |dy| <= 6 cells placed inside free space covers it. A straight
// free strip along the grid axes survives iff it is at least 13 cells wide: strips of <= 12 cells
// vanish (<= 0.60 m at 0.05 m, <= 1.80 m at 0.15 m); at 45 degrees the threshold is ~9 cells.
// Convex corners of free space lose the triangle dx + dy < 6 cells. See doc/octomap_merge.md and
// test/octomap_merge/cleanup_test.cpp, which measures these widths.
#pragma once

#include <cstddef>

#include <opencv2/core.hpp>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/octomap_merge/params.h"

namespace tmrrt::octomap_merge {

/// Clean a state image (see warp.h) in place; returns the number of free cells made unknown.
/// Cells outside the image count as not free. Throws std::invalid_argument on bad params.
std::size_t cleanupStateImage(cv::Mat& state, const CleanupParams& params);

/// A cleaned copy of `map` (params.enabled is ignored: this always cleans).
map2d::Map2D cleanupMap(const map2d::Map2D& map, const CleanupParams& params = {});

/// Clean `map` in place through Map2D::assign, so only the removed cells touch the OcTree.
/// Returns the number of free cells made unknown.
std::size_t cleanupInPlace(map2d::Map2D& map, const CleanupParams& params = {});

}  // namespace tmrrt::octomap_merge
