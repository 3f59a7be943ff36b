#include "tmrrt/sim/world.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <yaml-cpp/yaml.h>
#include <opencv2/imgproc.hpp>

#include "tmrrt/map2d/map_io.h"

namespace tmrrt::sim {

World::World(map2d::Map2D truth, std::string name)
    : name_(std::move(name)), truth_(std::move(truth)) {
  if (truth_.empty()) throw std::invalid_argument("world '" + name_ + "': the map is empty");
  const int w = width(), h = height();
  blocked_.resize(static_cast<std::size_t>(w) * h);
  const auto& r = truth_.raster();
  for (std::size_t i = 0; i < r.size(); ++i)
    blocked_[i] = r[i] != static_cast<std::int8_t>(map2d::Cell::Free);
  // Euclidean distance transform with a blocked one-cell border (outside counts as blocked).
  cv::Mat src(h + 2, w + 2, CV_8U, cv::Scalar(0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (!blocked_[static_cast<std::size_t>(y) * w + x]) src.at<std::uint8_t>(y + 1, x + 1) = 255;
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  clearance_.assign(static_cast<std::size_t>(w + 2) * (h + 2), 0.f);
  const float res = static_cast<float>(resolution());
  for (int y = 0; y < h + 2; ++y)
    for (int x = 0; x < w + 2; ++x)
      clearance_[static_cast<std::size_t>(y) * (w + 2) + x] = dist.at<float>(y, x) * res;
}

bool World::discCollides(double x, double y, double radius) const {
  const double res = resolution();
  const auto c = truth_.worldToCellUnchecked(x, y);
  const double d = clearance(c.x, c.y);
  if (d - res * std::sqrt(2.) >= radius) return false;  // certainly free
  if (d + res * std::sqrt(0.5) < radius) return true;   // certainly hits
  const double ox = info().origin_x, oy = info().origin_y;
  const int r = static_cast<int>(std::ceil(radius / res)) + 1;
  const double r2 = radius * radius;
  for (int iy = c.y - r; iy <= c.y + r; ++iy) {
    for (int ix = c.x - r; ix <= c.x + r; ++ix) {
      if (!blocked(ix, iy)) continue;
      const double x0 = ox + ix * res, y0 = oy + iy * res;
      const double nx = std::clamp(x, x0, x0 + res) - x;
      const double ny = std::clamp(y, y0, y0 + res) - y;
      if (nx * nx + ny * ny < r2) return true;
    }
  }
  return false;
}

std::optional<Eigen::Vector2d> World::nearestObstacle(double x, double y,
                                                      double max_distance) const {
  const double res = resolution();
  const auto c = truth_.worldToCellUnchecked(x, y);
  if (clearance(c.x, c.y) - res * std::sqrt(2.) >= max_distance) return std::nullopt;
  const double ox = info().origin_x, oy = info().origin_y;
  const int r = static_cast<int>(std::ceil(max_distance / res)) + 1;
  double best = max_distance * max_distance;
  std::optional<Eigen::Vector2d> out;
  for (int iy = c.y - r; iy <= c.y + r; ++iy) {
    for (int ix = c.x - r; ix <= c.x + r; ++ix) {
      if (!blocked(ix, iy)) continue;
      const double x0 = ox + ix * res, y0 = oy + iy * res;
      const double px = std::clamp(x, x0, x0 + res), py = std::clamp(y, y0, y0 + res);
      const double d2 = (px - x) * (px - x) + (py - y) * (py - y);
      if (d2 <= best) {
        best = d2;
        out = Eigen::Vector2d(px, py);
      }
    }
  }
  return out;
}

std::shared_ptr<const World> loadWorld(const std::string& yaml_path) {
  const std::string name = std::filesystem::path(yaml_path).stem().string();
  return std::make_shared<const World>(map2d::loadMap(yaml_path), name);
}

std::map<std::string, std::vector<Pose2D>> loadStartSets(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("start file " + path + ": cannot read: " + e.what());
  }
  if (!root.IsMap())
    throw std::invalid_argument("start file " + path + ": must map set names to pose lists");
  std::map<std::string, std::vector<Pose2D>> sets;
  for (const auto& kv : root) {
    const auto set = kv.first.as<std::string>();
    if (!kv.second.IsSequence())
      throw std::invalid_argument("start file " + path + ": set '" + set + "' must be a list");
    for (std::size_t i = 0; i < kv.second.size(); ++i) {
      std::vector<double> v;
      try {
        v = kv.second[i].as<std::vector<double>>();
      } catch (const YAML::Exception&) {
      }
      if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
        throw std::invalid_argument("start file " + path + ": " + set + "[" + std::to_string(i) +
                                    "] must be [x, y, yaw] (finite)");
      sets[set].push_back({v[0], v[1], v[2]});
    }
  }
  return sets;
}

namespace {

/// Collision-free cells of the largest 8-connected component, and the BFS that found them.
std::vector<int> largestFreeComponent(const World& world, double radius) {
  const int w = world.width(), h = world.height();
  std::vector<std::uint8_t> ok(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto c = world.truth().cellToWorld(x, y);
      ok[static_cast<std::size_t>(y) * w + x] =
          !world.blocked(x, y) && !world.discCollides(c.x(), c.y(), radius);
    }
  std::vector<int> label(ok.size(), -1), best;
  int next = 0;
  for (std::size_t s = 0; s < ok.size(); ++s) {
    if (!ok[s] || label[s] >= 0) continue;
    std::vector<int> comp{static_cast<int>(s)};
    label[s] = next;
    for (std::size_t k = 0; k < comp.size(); ++k) {
      const int cx = comp[k] % w, cy = comp[k] / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = cx + dx, ny = cy + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int n = ny * w + nx;
          if (ok[n] && label[n] < 0) {
            label[n] = next;
            comp.push_back(n);
          }
        }
    }
    ++next;
    if (comp.size() > best.size()) best.swap(comp);
  }
  std::sort(best.begin(), best.end());
  return best;
}

}  // namespace

std::vector<Pose2D> defaultStarts(const World& world, const std::string& map_yaml,
                                  std::size_t count, const std::string& set, double radius,
                                  double spacing) {
  if (set != "close" && set != "far")
    throw std::invalid_argument("start set '" + set + "' is unknown (close, far)");
  std::filesystem::path starts_file(map_yaml);
  starts_file.replace_extension(".starts.yaml");
  if (!map_yaml.empty() && std::filesystem::exists(starts_file)) {
    const auto sets = loadStartSets(starts_file.string());
    const auto it = sets.find(set);
    if (it != sets.end() && it->second.size() >= count)
      return {it->second.begin(), it->second.begin() + static_cast<std::ptrdiff_t>(count)};
  }
  // Starts lie in the largest region that leaves room around the footprint: the navigator's
  // lethal radius is robot radius + inflation_margin (0.08 m by default), so a start that only
  // clears the footprint can sit in a spot no plan leaves (seen on willow-full, whose
  // farthest-point starts ended in the tips of narrow passages).
  constexpr double kStartMargin = 0.15;  // [m]
  auto comp = largestFreeComponent(world, radius + kStartMargin);
  if (comp.empty()) comp = largestFreeComponent(world, radius);
  if (comp.empty())
    throw std::invalid_argument("world '" + world.name() + "': no collision-free cell for a start");
  const int w = world.width();
  auto pos = [&](int idx) { return world.truth().cellToWorld(idx % w, idx / w); };
  std::vector<int> chosen;
  if (set == "close") {
    // Most open cell first, then cells in order of distance from it, `spacing` apart.
    int seed = comp.front();
    for (int c : comp)
      if (world.clearance(c % w, c / w) > world.clearance(seed % w, seed / w)) seed = c;
    std::vector<std::pair<double, int>> order;
    for (int c : comp) order.emplace_back((pos(c) - pos(seed)).norm(), c);
    std::sort(order.begin(), order.end());
    for (const auto& [d, c] : order) {
      bool ok = true;
      for (int o : chosen) ok = ok && (pos(c) - pos(o)).norm() >= spacing - 1e-9;
      if (ok) chosen.push_back(c);
      if (chosen.size() == count) break;
    }
  } else {
    chosen.push_back(comp.front());
    std::vector<double> dmin(comp.size(), std::numeric_limits<double>::infinity());
    while (chosen.size() < count) {
      std::size_t arg = 0;
      for (std::size_t k = 0; k < comp.size(); ++k) {
        dmin[k] = std::min(dmin[k], (pos(comp[k]) - pos(chosen.back())).norm());
        if (dmin[k] > dmin[arg]) arg = k;
      }
      if (dmin[arg] < 2. * radius) break;
      chosen.push_back(comp[arg]);
    }
  }
  if (chosen.size() < count)
    throw std::invalid_argument("world '" + world.name() + "': room for only " +
                                std::to_string(chosen.size()) + " robots in set '" + set + "'");
  std::vector<Pose2D> out;
  for (int c : chosen) out.push_back({pos(c).x(), pos(c).y(), 0.});
  return out;
}

}  // namespace tmrrt::sim
