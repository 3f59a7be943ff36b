#include "robot_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge::bench {

GroundTruth makeGroundTruth(const std::string& name, const map2d::Map2D& map) {
  GroundTruth gt;
  gt.name = name;
  gt.state = toStateImage(map);
  gt.grid = map.info();
  cv::Mat free_mask = gt.state == kStateFree;
  cv::distanceTransform(free_mask, gt.clearance, cv::DIST_L2, 3);
  gt.clearance *= gt.grid.resolution;
  return gt;
}

namespace {
float clearanceAt(const GroundTruth& gt, const Eigen::Vector2d& p) {
  const int x = static_cast<int>(std::floor((p.x() - gt.grid.origin_x) / gt.grid.resolution));
  const int y = static_cast<int>(std::floor((p.y() - gt.grid.origin_y) / gt.grid.resolution));
  if (x < 0 || y < 0 || x >= gt.grid.width || y >= gt.grid.height) return 0.f;
  return gt.clearance.at<float>(y, x);
}
}  // namespace

Eigen::Vector2d randomFreePoint(const GroundTruth& gt, double clearance_m, std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(gt.grid.origin_x,
                                            gt.grid.origin_x + gt.grid.width * gt.grid.resolution);
  std::uniform_real_distribution<double> uy(gt.grid.origin_y,
                                            gt.grid.origin_y + gt.grid.height * gt.grid.resolution);
  for (int i = 0; i < 100000; ++i) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (clearanceAt(gt, p) >= clearance_m) return p;
  }
  throw std::runtime_error(gt.name + ": no free point with clearance " +
                           std::to_string(clearance_m));
}

std::vector<Eigen::Vector2d> randomWalk(const GroundTruth& gt, Eigen::Vector2d start, int steps,
                                        double step_m, double clearance_m, std::mt19937& rng) {
  std::vector<Eigen::Vector2d> path{start};
  std::uniform_real_distribution<double> ua(-M_PI, M_PI);
  std::normal_distribution<double> turn(0., 0.4);
  double heading = ua(rng);
  Eigen::Vector2d p = start;
  for (int s = 0; s < steps; ++s) {
    bool moved = false;
    for (int tries = 0; tries < 40 && !moved; ++tries) {
      const double h = tries == 0 ? heading + turn(rng) : ua(rng);
      const Eigen::Vector2d q = p + step_m * Eigen::Vector2d(std::cos(h), std::sin(h));
      bool ok = true;
      for (int k = 1; k <= 5 && ok; ++k) ok = clearanceAt(gt, p + (q - p) * k / 5.) >= clearance_m;
      if (ok) {
        p = q;
        heading = h;
        moved = true;
      }
    }
    path.push_back(p);
  }
  return path;
}

std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& path, double spacing_m) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n =
        std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).norm() / spacing_m)));
    for (int k = 0; k < n; ++k) out.push_back(path[i] + (path[i + 1] - path[i]) * (double(k) / n));
  }
  if (!path.empty()) out.push_back(path.back());
  return out;
}

cv::Mat visibleMask(const GroundTruth& gt, const std::vector<Eigen::Vector2d>& poses,
                    double range_m, int beams) {
  cv::Mat vis(gt.state.size(), CV_8U, cv::Scalar(0));
  const double res = gt.grid.resolution, step = 0.5 * res;
  for (const auto& p : poses) {
    for (int b = 0; b < beams; ++b) {
      const double a = 2. * M_PI * b / beams;
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      for (double r = 0.; r <= range_m; r += step) {
        const Eigen::Vector2d q = p + r * d;
        const int x = static_cast<int>(std::floor((q.x() - gt.grid.origin_x) / res));
        const int y = static_cast<int>(std::floor((q.y() - gt.grid.origin_y) / res));
        if (x < 0 || y < 0 || x >= gt.grid.width || y >= gt.grid.height) break;
        const std::uint8_t s = gt.state.at<std::uint8_t>(y, x);
        vis.at<std::uint8_t>(y, x) = 255;
        if (s != kStateFree) break;  // occupied or (opaque) unknown: the beam's hit
      }
    }
  }
  return vis;
}

map2d::Map2D robotMap(const GroundTruth& gt, const cv::Mat& visible, const Pose2D& gt_from_robot,
                      double resolution) {
  cv::Mat seen(gt.state.size(), CV_8U, cv::Scalar(kStateUnknown));
  gt.state.copyTo(seen, visible);
  seen.setTo(cv::Scalar(kStateOccupied), visible & (gt.state == kStateUnknown));
  std::vector<cv::Point> pts;
  cv::findNonZero(visible, pts);
  if (pts.empty()) return map2d::Map2D(map2d::GridInfo{0, 0, resolution, 0., 0.});
  const cv::Rect box = cv::boundingRect(pts);
  // The seen box's corners in the robot frame, snapped outwards to the robot's cell lattice.
  const Pose2D robot_from_gt = gt_from_robot.inverse();
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (int cx : {box.x, box.x + box.width})
    for (int cy : {box.y, box.y + box.height}) {
      const Eigen::Vector2d w(gt.grid.origin_x + cx * gt.grid.resolution,
                              gt.grid.origin_y + cy * gt.grid.resolution);
      const Eigen::Vector2d r = robot_from_gt.apply(w);
      x0 = std::min(x0, r.x());
      y0 = std::min(y0, r.y());
      x1 = std::max(x1, r.x());
      y1 = std::max(y1, r.y());
    }
  map2d::GridInfo g;
  g.resolution = resolution;
  g.origin_x = std::floor(x0 / resolution - 2) * resolution;
  g.origin_y = std::floor(y0 / resolution - 2) * resolution;
  g.width = static_cast<int>(std::ceil((x1 - g.origin_x) / resolution)) + 2;
  g.height = static_cast<int>(std::ceil((y1 - g.origin_y) / resolution)) + 2;
  const cv::Mat img =
      warpToGrid(seen, gt.grid, robot_from_gt, g, cv::Rect(0, 0, g.width, g.height));
  std::vector<std::int8_t> grid;
  stateToOccupancy(img, grid);
  map2d::Map2D m(g);
  m.assign(grid);
  return m;
}

}  // namespace tmrrt::octomap_merge::bench
