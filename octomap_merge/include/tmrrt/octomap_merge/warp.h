// Rasters of cell states and their warping from one grid into another.
//
// A "state image" is a CV_8U cv::Mat with one pixel per cell, row y = map row y (row 0 at the
// bottom, as in Map2D; pixel (u, v) is cell (x = u, y = v), so no mirroring is involved) and the
// values below, ordered so that a per-pixel max gives occupied > free > unknown.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/octomap_merge/pose2d.h"

namespace tmrrt::octomap_merge {

constexpr std::uint8_t kStateUnknown = 0;
constexpr std::uint8_t kStateFree = 1;
constexpr std::uint8_t kStateOccupied = 2;

/// The state image of a map (a new buffer).
cv::Mat toStateImage(const map2d::Map2D& map);
/// OccupancyGrid values (-1 / 0 / 100) of a state image, row-major, into `out` (resized).
void stateToOccupancy(const cv::Mat& state, std::vector<std::int8_t>& out);

/// The sub-rectangle of the `dst` grid [cells] that a `src` grid placed at `dst_from_src` covers
/// (its rotated rectangle's bounding box plus one cell), clipped to `dst`; empty if none.
cv::Rect coveredRect(const map2d::GridInfo& src, const Pose2D& dst_from_src,
                     const map2d::GridInfo& dst);
/// True if part of the src rectangle placed at dst_from_src falls outside the dst rectangle.
bool extendsOutside(const map2d::GridInfo& src, const Pose2D& dst_from_src,
                    const map2d::GridInfo& dst);

/// The 2 x 3 matrix M for cv::warpAffine(..., WARP_INVERSE_MAP): pixel (u, v) of the ROI at
/// `roi_x0, roi_y0` in the dst grid samples src pixel round(M (u, v, 1)^T), which is the src cell
/// containing the dst cell's centre (exact inverse mapping of cell centres, up to OpenCV's
/// 1/1024-pixel fixed point).
cv::Matx23d dstToSrcMatrix(const map2d::GridInfo& src, const Pose2D& dst_from_src,
                           const map2d::GridInfo& dst, int roi_x0, int roi_y0);

/// Warp a per-cell image (state CV_8U or log-odds CV_32F) of the src grid into `roi` of the dst
/// grid with nearest-neighbour sampling; cells outside src read `border` (unknown = 0). When the
/// src grid is finer than dst, a state image is first max-filtered over the dst cell footprint so
/// that thin walls are not lost by sampling (log-odds images: summed over the footprint is not
/// done; they are sampled as is).
cv::Mat warpToGrid(const cv::Mat& src_image, const map2d::GridInfo& src, const Pose2D& dst_from_src,
                   const map2d::GridInfo& dst, const cv::Rect& roi, double border = 0.);

/// Nearest-neighbour warp of a map's cell states into parts of a layer, without converting the
/// whole map: `layer` is the CV_8U state image over `roi` of the dst grid, and every rectangle of
/// `rects` (dst grid cells, inside `roi`) is resampled from `src`'s raster with the matrix of
/// dstToSrcMatrix() for that rectangle's corner. Warping a layer rectangle by rectangle on a fixed
/// tiling gives the same pixels whichever subset of the tiles is redone, which is what the
/// incremental merge relies on. Cells outside src read unknown. Requires src no finer than dst
/// (no footprint max-filter here; warpToGrid() does that).
void warpStatesInto(const map2d::Map2D& src, const Pose2D& dst_from_src, const map2d::GridInfo& dst,
                    const cv::Rect& roi, const std::vector<cv::Rect>& rects, cv::Mat& layer);

}  // namespace tmrrt::octomap_merge
