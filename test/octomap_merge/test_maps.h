// Synthetic maps for the octomap_merge tests.
#pragma once

#include <vector>

#include <opencv2/imgproc.hpp>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge::testing {

/// A map from a state image (row 0 = map row 0).
inline map2d::Map2D fromState(const cv::Mat& state, const map2d::GridInfo& info) {
  map2d::Map2D m(info);
  std::vector<std::int8_t> g;
  stateToOccupancy(state, g);
  m.assign(g);
  return m;
}

/// An irregular room layout: free box with walls and a few interior wall pieces (w x h cells).
inline cv::Mat roomsState(int w, int h) {
  cv::Mat s(h, w, CV_8U, cv::Scalar(kStateUnknown));
  cv::rectangle(s, {2, 2}, {w - 3, h - 3}, cv::Scalar(kStateFree), cv::FILLED);
  cv::rectangle(s, {2, 2}, {w - 3, h - 3}, cv::Scalar(kStateOccupied), 1);
  cv::line(s, {w / 3, 2}, {w / 3, h / 2}, cv::Scalar(kStateOccupied));
  cv::line(s, {w / 3, h / 2}, {w / 2, h / 2}, cv::Scalar(kStateOccupied));
  cv::line(s, {2 * w / 3, h - 3}, {2 * w / 3, h / 3}, cv::Scalar(kStateOccupied));
  cv::rectangle(s, {w / 5, 3 * h / 4}, {w / 5 + 4, 3 * h / 4 + 6}, cv::Scalar(kStateOccupied),
                cv::FILLED);
  return s;
}

}  // namespace tmrrt::octomap_merge::testing
