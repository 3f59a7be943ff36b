#include "tmrrt/octomap_merge/warp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace tmrrt::octomap_merge {

namespace {

/// OccupancyGrid value read as uint8 (-1 = 255, 0, 100) -> state.
const cv::Mat& occupancyToStateLut() {
  static const cv::Mat lut = [] {
    cv::Mat l(1, 256, CV_8U, cv::Scalar(kStateUnknown));
    l.at<std::uint8_t>(0) = kStateFree;        // 0 = free
    l.at<std::uint8_t>(100) = kStateOccupied;  // 100 = occupied, 255 (= -1) unknown
    return l;
  }();
  return lut;
}

/// The raster is int8 (-1 / 0 / 100); read it as uint8 through a header without copying.
cv::Mat rasterHeader(const map2d::Map2D& map) {
  return cv::Mat(map.height(), map.width(), CV_8U, const_cast<std::int8_t*>(map.raster().data()));
}

}  // namespace

cv::Mat toStateImage(const map2d::Map2D& map) {
  cv::Mat state(map.height(), map.width(), CV_8U);
  if (map.empty()) return state;
  cv::LUT(rasterHeader(map), occupancyToStateLut(), state);
  return state;
}

void stateToOccupancy(const cv::Mat& state, std::vector<std::int8_t>& out) {
  CV_Assert(state.type() == CV_8U);
  out.resize(state.total());
  static const std::int8_t values[3] = {-1, 0, 100};
  for (int y = 0; y < state.rows; ++y) {
    const std::uint8_t* row = state.ptr<std::uint8_t>(y);
    std::int8_t* o = out.data() + static_cast<std::size_t>(y) * state.cols;
    for (int x = 0; x < state.cols; ++x) o[x] = values[std::min<std::uint8_t>(row[x], 2)];
  }
}

namespace {

/// Corners of the src rectangle in dst cell coordinates (continuous, cell k spans [k, k + 1)).
std::array<Eigen::Vector2d, 4> cornersInDst(const map2d::GridInfo& src, const Pose2D& dst_from_src,
                                            const map2d::GridInfo& dst) {
  const double w = src.width * src.resolution, h = src.height * src.resolution;
  std::array<Eigen::Vector2d, 4> c;
  const Eigen::Vector2d o(src.origin_x, src.origin_y);
  const Eigen::Vector2d d(dst.origin_x, dst.origin_y);
  const Eigen::Vector2d local[4] = {{0, 0}, {w, 0}, {0, h}, {w, h}};
  for (int i = 0; i < 4; ++i) c[i] = (dst_from_src.apply(o + local[i]) - d) / dst.resolution;
  return c;
}

}  // namespace

cv::Rect coveredRect(const map2d::GridInfo& src, const Pose2D& dst_from_src,
                     const map2d::GridInfo& dst) {
  if (src.width == 0 || src.height == 0 || dst.width == 0 || dst.height == 0) return {};
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& p : cornersInDst(src, dst_from_src, dst)) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const double lx = std::max(0., std::floor(x0) - 1.), ly = std::max(0., std::floor(y0) - 1.);
  const double hx = std::min<double>(dst.width, std::ceil(x1) + 1.);
  const double hy = std::min<double>(dst.height, std::ceil(y1) + 1.);
  if (hx <= lx || hy <= ly) return {};
  return {static_cast<int>(lx), static_cast<int>(ly), static_cast<int>(hx - lx),
          static_cast<int>(hy - ly)};
}

bool extendsOutside(const map2d::GridInfo& src, const Pose2D& dst_from_src,
                    const map2d::GridInfo& dst) {
  constexpr double kEps = 1e-6;
  for (const auto& p : cornersInDst(src, dst_from_src, dst))
    if (p.x() < -kEps || p.y() < -kEps || p.x() > dst.width + kEps || p.y() > dst.height + kEps)
      return true;
  return false;
}

cv::Matx23d dstToSrcMatrix(const map2d::GridInfo& src, const Pose2D& dst_from_src,
                           const map2d::GridInfo& dst, int roi_x0, int roi_y0) {
  // dst pixel (u, v) -> world w = O_d + (roi0 + (u, v) + 0.5) r_d -> src frame p = R^T (w - t)
  // -> src pixel coordinate (p - O_s) / r_s - 0.5 (pixel centres at integers, OpenCV rounds).
  const Eigen::Matrix2d rt = dst_from_src.rotation().transpose();
  const Eigen::Matrix2d a = rt * (dst.resolution / src.resolution);
  const Eigen::Vector2d w0(dst.origin_x + (roi_x0 + 0.5) * dst.resolution,
                           dst.origin_y + (roi_y0 + 0.5) * dst.resolution);
  const Eigen::Vector2d b =
      (rt * (w0 - dst_from_src.translation()) - Eigen::Vector2d(src.origin_x, src.origin_y)) /
          src.resolution -
      Eigen::Vector2d(0.5, 0.5);
  return {a(0, 0), a(0, 1), b.x(), a(1, 0), a(1, 1), b.y()};
}

cv::Mat warpToGrid(const cv::Mat& src_image, const map2d::GridInfo& src, const Pose2D& dst_from_src,
                   const map2d::GridInfo& dst, const cv::Rect& roi, double border) {
  if (src_image.rows != src.height || src_image.cols != src.width)
    throw std::invalid_argument("warpToGrid: image is " + std::to_string(src_image.cols) + " x " +
                                std::to_string(src_image.rows) + ", the grid " +
                                std::to_string(src.width) + " x " + std::to_string(src.height));
  if (roi.empty() || src_image.empty())
    return cv::Mat(roi.size(), src_image.type(), cv::Scalar(border));
  cv::Mat sampled = src_image;
  const double ratio = dst.resolution / src.resolution;
  if (src_image.type() == CV_8U && ratio > 1.01) {
    // Finer source: max over the dst cell's footprint so that thin walls survive sampling.
    const int k = static_cast<int>(std::ceil(ratio)) | 1;  // odd, centred
    cv::dilate(src_image, sampled, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)),
               cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(kStateUnknown));
  }
  cv::Mat out;
  cv::warpAffine(sampled, out, cv::Mat(dstToSrcMatrix(src, dst_from_src, dst, roi.x, roi.y)),
                 roi.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar(border));
  return out;
}

void warpStatesInto(const map2d::Map2D& src, const Pose2D& dst_from_src, const map2d::GridInfo& dst,
                    const cv::Rect& roi, const std::vector<cv::Rect>& rects, cv::Mat& layer) {
  CV_Assert(layer.type() == CV_8U && layer.rows == roi.height && layer.cols == roi.width);
  const cv::Mat raster = rasterHeader(src);
  for (const cv::Rect& r : rects) {
    CV_Assert((r & roi) == r);
    cv::Mat part = layer(r - roi.tl());  // a header: warpAffine writes into the layer
    if (src.empty()) {
      part.setTo(cv::Scalar(kStateUnknown));
      continue;
    }
    cv::warpAffine(raster, part, cv::Mat(dstToSrcMatrix(src.info(), dst_from_src, dst, r.x, r.y)),
                   r.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                   cv::Scalar(255));  // 255 = -1 = unknown
    cv::LUT(part, occupancyToStateLut(), part);
  }
}

}  // namespace tmrrt::octomap_merge
