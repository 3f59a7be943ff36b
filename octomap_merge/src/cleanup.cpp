#include "tmrrt/octomap_merge/cleanup.h"

#include <vector>

#include <opencv2/imgproc.hpp>

#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {
namespace {

std::size_t cleanupValidated(cv::Mat& state, const CleanupParams& params) {
  CV_Assert(state.type() == CV_8U);
  if (state.empty()) return 0;
  cv::Mat free_mask = state == kStateFree;
  const cv::Mat kernel = cv::getStructuringElement(
      cv::MORPH_ELLIPSE, cv::Size(params.kernel_size, params.kernel_size));
  cv::Mat opened;
  // Outside the map is unknown: a constant 0 border, for the erosion and the dilation alike.
  cv::erode(free_mask, opened, kernel, cv::Point(-1, -1), params.iterations, cv::BORDER_CONSTANT,
            cv::Scalar(0));
  cv::dilate(opened, opened, kernel, cv::Point(-1, -1), params.iterations, cv::BORDER_CONSTANT,
             cv::Scalar(0));
  cv::Mat removed;
  cv::bitwise_and(free_mask, ~opened, removed);
  const std::size_t n = static_cast<std::size_t>(cv::countNonZero(removed));
  state.setTo(cv::Scalar(kStateUnknown), removed);
  return n;
}

}  // namespace

std::size_t cleanupStateImage(cv::Mat& state, const CleanupParams& params) {
  params.validate();
  return cleanupValidated(state, params);
}

std::size_t cleanupInPlace(map2d::Map2D& map, const CleanupParams& params) {
  params.validate();
  if (map.empty()) return 0;
  cv::Mat state = toStateImage(map);
  const std::size_t n = cleanupValidated(state, params);
  if (n == 0) return 0;
  std::vector<std::int8_t> grid;
  stateToOccupancy(state, grid);
  map.assign(grid);
  return n;
}

map2d::Map2D cleanupMap(const map2d::Map2D& map, const CleanupParams& params) {
  params.validate();
  map2d::Map2D out(map);
  cleanupInPlace(out, params);
  return out;
}

}  // namespace tmrrt::octomap_merge
