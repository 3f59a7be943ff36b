#include "tmrrt/explore/pipeline_render.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace tmrrt::explore {

void renderPipelineState(const assigner::ExplorationSystem& system, const std::string& png_path) {
  const map2d::Map2D& map = system.cleanedMap();
  const map2d::Map2D& raw = system.mergedMap();
  const bool same_grid = raw.width() == map.width() && raw.height() == map.height();
  if (map.empty()) throw std::runtime_error("renderPipelineState: no merged map yet");
  const int w = map.width(), h = map.height();
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    auto* row = img.ptr<cv::Vec3b>(h - 1 - y);  // north up
    for (int x = 0; x < w; ++x) {
      switch (map.cellUnchecked(x, y)) {
        case map2d::Cell::Free:
          row[x] = {255, 255, 255};
          break;
        case map2d::Cell::Occupied:
          row[x] = {0, 0, 0};
          break;
        default:  // unknown; light blue where only the cleanup made it unknown
          row[x] = same_grid && raw.cellUnchecked(x, y) == map2d::Cell::Free
                       ? cv::Vec3b{255, 220, 170}
                       : cv::Vec3b{160, 160, 160};
      }
    }
  }
  // Markers are sized in metres so that the picture reads the same at any resolution.
  const double res = map.resolution();
  const auto px = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d o = map.origin();
    return cv::Point(static_cast<int>(std::floor((p.x() - o.x()) / res)),
                     h - 1 - static_cast<int>(std::floor((p.y() - o.y()) / res)));
  };
  const int unit = std::max(1, static_cast<int>(std::lround(0.1 / res)));  // 0.1 m [px]
  for (const auto& q : system.invalidFrontiers()) {
    const cv::Point c = px(q);
    cv::line(img, c - cv::Point(2 * unit, 2 * unit), c + cv::Point(2 * unit, 2 * unit), {255, 0, 0},
             unit);
    cv::line(img, c - cv::Point(2 * unit, -2 * unit), c + cv::Point(2 * unit, -2 * unit),
             {255, 0, 0}, unit);
  }
  for (const auto& f : system.frontiers()) {
    const int r =
        unit * (1 + static_cast<int>(std::lround(2. * std::sqrt(std::max(0., f.info_gain)))));
    cv::circle(img, px(f.position), r, {0, 0, 255}, cv::FILLED);
  }
  const auto robots = system.robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (!robots[i].world_pose) continue;
    const cv::Point c = px({robots[i].world_pose->x, robots[i].world_pose->y});
    if (const auto goal = system.currentGoal(i)) cv::line(img, c, px(*goal), {0, 140, 255}, unit);
    cv::circle(img, c, 2 * unit, {0, 160, 0}, cv::FILLED);
  }
  if (!cv::imwrite(png_path, img)) throw std::runtime_error("cannot write " + png_path);
}

}  // namespace tmrrt::explore
