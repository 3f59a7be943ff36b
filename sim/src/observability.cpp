#include "tmrrt/sim/observability.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "tmrrt/sim/grid_ray.h"

namespace tmrrt::sim {
namespace {

// 1: dense rays (half a cell at full range). 2: the LiDAR's own beams at several yaw offsets,
// range_min, beam count in the key. 3: the seen set, robust views and opening. 4: a start on the
// pose lattice no longer empties that pose's lattice view (same sets on map_a, map_b, willow-full).
// 5: the opening keeps only what grows back from cores that hold a reachable pose.
constexpr std::uint32_t kCacheVersion = 5;

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

std::uint64_t cacheKey(const World& world, const std::vector<Pose2D>& starts, const LidarParams& lidar,
                       const ObservabilityOptions& opt) {
  const double radius = opt.robot_radius + opt.reach_margin, stride = opt.stride;
  const double range = lidar.range_max, range_min = lidar.range_min;
  std::uint64_t h = 1469598103934665603ull;
  h = fnv(h, &kCacheVersion, sizeof kCacheVersion);
  const auto& r = world.truth().raster();
  h = fnv(h, r.data(), r.size());
  const auto& i = world.info();
  const double robust = opt.robust_views ? 1. : 0.;
  for (double v : {i.resolution, i.origin_x, i.origin_y, radius, range, range_min, stride, robust, opt.opening})
    h = fnv(h, &v, sizeof v);
  const int wh[3] = {i.width, i.height, lidar.beams};
  h = fnv(h, wh, sizeof wh);
  for (const auto& s : starts)
    for (double v : {s.x, s.y}) h = fnv(h, &v, sizeof v);
  return h;
}

bool readCache(const std::string& file, std::size_t n, Observability& o) {
  std::ifstream f(file, std::ios::binary);
  if (!f) return false;
  std::uint64_t cells = 0;
  f.read(reinterpret_cast<char*>(&cells), sizeof cells);
  if (!f || cells != n) return false;
  o.observable.resize(n);
  o.seen.resize(n);
  o.reach_distance.resize(n);
  f.read(reinterpret_cast<char*>(o.observable.data()), static_cast<std::streamsize>(n));
  f.read(reinterpret_cast<char*>(o.seen.data()), static_cast<std::streamsize>(n));
  f.read(reinterpret_cast<char*>(o.reach_distance.data()), static_cast<std::streamsize>(n * sizeof(float)));
  return static_cast<bool>(f);
}

void writeCache(const std::string& file, const Observability& o) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(file).parent_path(), ec);
  const std::string tmp = file + ".tmp";
  std::ofstream f(tmp, std::ios::binary);
  if (!f) return;  // the cache is an optimisation: no cache, no error
  const std::uint64_t cells = o.observable.size();
  f.write(reinterpret_cast<const char*>(&cells), sizeof cells);
  f.write(reinterpret_cast<const char*>(o.observable.data()), static_cast<std::streamsize>(cells));
  f.write(reinterpret_cast<const char*>(o.seen.data()), static_cast<std::streamsize>(cells));
  f.write(reinterpret_cast<const char*>(o.reach_distance.data()), static_cast<std::streamsize>(cells * sizeof(float)));
  f.close();
  std::filesystem::rename(tmp, file, ec);
}

void finalise(Observability& o) {
  o.count = 0;
  o.seen_count = 0;
  o.max_reach_distance = 0.;
  for (std::size_t i = 0; i < o.observable.size(); ++i) {
    o.seen_count += o.seen[i] ? 1u : 0u;
    if (o.observable[i]) {
      ++o.count;
      o.max_reach_distance = std::max(o.max_reach_distance, static_cast<double>(o.reach_distance[i]));
    }
  }
}

// The opening of the pipeline's cleanup (octomap_merge/cleanup.h: 3 x 3 ellipse, cells outside
// the map count as not free) on the observable mask, keeping only what grows back from the cores
// (the eroded mask's 8-connected regions) that hold a reachable pose. A region whose core is cut
// off from where the robots stand was seen only through a gap narrower than the cleanup keeps (a
// slit, a glass gap, a crack in a SLAM map's wall): no frontier of the cleaned merged map leads
// there. Removed cells lose their reach distance.
void openObservable(Observability& o, int w, int h, int iterations,
                    const std::vector<int>& reachable) {
  if (iterations <= 0) return;
  cv::Mat mask(h, w, CV_8U, o.observable.data());
  cv::Mat core;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  cv::erode(mask, core, kernel, cv::Point(-1, -1), iterations, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat labels;
  const int count = cv::connectedComponents(core, labels, 8, CV_32S);
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(count), 0);
  for (int c : reachable) {
    const int label = labels.at<int>(c / w, c % w);
    if (label > 0) keep[static_cast<std::size_t>(label)] = 1;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (!keep[static_cast<std::size_t>(labels.at<int>(y, x))]) core.at<std::uint8_t>(y, x) = 0;
  cv::Mat opened;
  cv::dilate(core, opened, kernel, cv::Point(-1, -1), iterations, cv::BORDER_CONSTANT,
             cv::Scalar(0));
  for (std::size_t i = 0; i < o.observable.size(); ++i)
    if (o.observable[i] && !opened.data[i]) {
      o.observable[i] = 0;
      o.reach_distance[i] = std::numeric_limits<float>::infinity();
    }
}

}  // namespace

int observabilityYawOffsets(const LidarParams& lidar, double resolution) {
  const double spacing = 2. * M_PI / lidar.beams * lidar.range_max;  // [m] between beams at full range
  return std::max(1, static_cast<int>(std::ceil(spacing / (0.5 * resolution) - 1e-9)));
}

Observability computeObservability(const World& world, const std::vector<Pose2D>& starts, double radius,
                                   double sensor_range, double stride, const std::string& cache_dir) {
  LidarParams lidar;
  lidar.range_max = sensor_range;
  return computeObservability(world, starts, radius, lidar, stride, cache_dir);
}

Observability computeObservability(const World& world, const std::vector<Pose2D>& starts, double radius,
                                   const LidarParams& lidar, double stride, const std::string& cache_dir,
                                   double reach_margin) {
  ObservabilityOptions opt;
  opt.robot_radius = radius;
  opt.reach_margin = reach_margin;
  opt.stride = stride;
  opt.cache_dir = cache_dir;
  return computeObservability(world, starts, lidar, opt);
}

Observability computeObservability(const World& world, const std::vector<Pose2D>& starts, const LidarParams& lidar,
                                   const ObservabilityOptions& opt) {
  const std::pair<const char*, double> checked[] = {{"robot_radius", opt.robot_radius},
                                                     {"reach_margin", opt.reach_margin},
                                                     {"stride", opt.stride},
                                                     {"opening", opt.opening}};
  for (const auto& [key, v] : checked)
    if (!std::isfinite(v) || v < 0.) throw std::invalid_argument(std::string("observability: ") + key + " must be finite and >= 0");
  const double radius = opt.robot_radius, reach_margin = opt.reach_margin, stride = opt.stride;
  const std::string& cache_dir = opt.cache_dir;
  const double range = lidar.range_max;
  const int w = world.width(), h = world.height();
  const auto n = static_cast<std::size_t>(w) * h;
  const double res = world.resolution();
  std::vector<int> start_cells;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto c = world.truth().worldToCell(starts[i].x, starts[i].y);
    if (!c || world.discCollides(starts[i].x, starts[i].y, radius))
      throw std::invalid_argument("starts[" + std::to_string(i) + "] is outside the map or in collision in world '" +
                                  world.name() + "'");
    start_cells.push_back(c->y * w + c->x);
  }
  Observability o;
  std::string cache_file;
  if (!cache_dir.empty()) {
    std::ostringstream name;
    name << cache_dir << "/observable_" << world.name() << "_" << std::hex << cacheKey(world, starts, lidar, opt)
         << ".bin";
    cache_file = name.str();
    if (readCache(cache_file, n, o)) {
      finalise(o);
      return o;
    }
  }
  // Reachable poses: Dijkstra (octile) over collision-free cells from all starts.
  std::vector<float> dist(n, std::numeric_limits<float>::infinity());
  std::vector<std::int8_t> ok(n, -1);  // -1 not tested, 0 collides, 1 free
  auto free_pose = [&](int i) {
    auto& v = ok[static_cast<std::size_t>(i)];
    if (v < 0) {
      const auto c = world.truth().cellToWorld(i % w, i / w);
      v = !world.blocked(i % w, i / w) && !world.discCollides(c.x(), c.y(), radius + reach_margin);
    }
    return v == 1;
  };
  using QE = std::pair<float, int>;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE>> q;
  for (int s : start_cells) {
    dist[static_cast<std::size_t>(s)] = 0.f;
    q.push({0.f, s});
  }
  std::vector<int> reachable;
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist[static_cast<std::size_t>(i)]) continue;
    reachable.push_back(i);
    const int cx = i % w, cy = i / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const int ni = ny * w + nx;
        if (!free_pose(ni)) continue;
        const float nd = d + static_cast<float>(res * ((dx && dy) ? std::sqrt(2.) : 1.));
        if (nd < dist[static_cast<std::size_t>(ni)]) {
          dist[static_cast<std::size_t>(ni)] = nd;
          q.push({nd, ni});
        }
      }
  }
  // Visibility from sampled poses: the LiDAR's beams at `offsets` yaw offsets each.
  const int s = std::max(1, static_cast<int>(std::lround(stride / res)));
  const int rays = lidar.beams * observabilityYawOffsets(lidar, res);
  const double min_t = lidar.range_min / res;
  std::vector<double> ca(static_cast<std::size_t>(rays)), sa(static_cast<std::size_t>(rays));
  for (int k = 0; k < rays; ++k) {
    ca[static_cast<std::size_t>(k)] = std::cos(2. * M_PI * k / rays);
    sa[static_cast<std::size_t>(k)] = std::sin(2. * M_PI * k / rays);
  }
  o.observable.assign(n, 0);
  o.seen.assign(n, 0);
  o.reach_distance.assign(n, std::numeric_limits<float>::infinity());
  const double max_t = range / res;
  // The cells pose `cell` marks free, each once (stamp: one number per call).
  std::vector<int> stamp(n, -1), ray;
  int calls = 0;
  auto view = [&](int cell, std::vector<int>& out) {
    out.clear();
    const int call = calls++;
    const int cx = cell % w, cy = cell / w;
    for (int k = 0; k < rays; ++k) {
      // The cells before the beam's obstacle cell; a return closer than range_min marks nothing.
      ray.clear();
      double end_t = max_t;
      traverseGrid(cx + 0.5, cy + 0.5, ca[static_cast<std::size_t>(k)], sa[static_cast<std::size_t>(k)], max_t,
                   [&](int ix, int iy, double t) {
                     if (world.blocked(ix, iy)) {
                       end_t = t;
                       return false;
                     }
                     ray.push_back(iy * w + ix);
                     return true;
                   });
      if (end_t < min_t) continue;
      for (int c : ray)
        if (stamp[static_cast<std::size_t>(c)] != call) {
          stamp[static_cast<std::size_t>(c)] = call;
          out.push_back(c);
        }
    }
  };
  auto mark = [&](const std::vector<int>& cells, float d0, bool observable) {
    for (int c : cells) {
      const auto cu = static_cast<std::size_t>(c);
      o.seen[cu] = 1;
      if (!observable) continue;
      o.observable[cu] = 1;
      if (d0 < o.reach_distance[cu]) o.reach_distance[cu] = d0;
    }
  };
  // The start poses' own views count as they are (the robots stand there).
  std::vector<int> cells;
  for (int st : start_cells) {
    view(st, cells);
    mark(cells, 0.f, true);
  }
  // The pose lattice (every s-th cell in x and y, reachable). With robust_views, a cell is
  // observable from lattice pose P only if P's reachable 4-neighbours on the lattice (one stride
  // away) see it too; the views are computed row by row, three lattice rows kept.
  const int lw = (w + s - 1) / s, lh = (h + s - 1) / s;
  std::vector<std::uint8_t> on_lattice(static_cast<std::size_t>(lw) * lh, 0);
  for (int i : reachable)
    if ((i % w) % s == 0 && (i / w) % s == 0)
      on_lattice[static_cast<std::size_t>((i / w) / s) * lw + (i % w) / s] = 1;
  auto lattice = [&](int gx, int gy) {
    return gx >= 0 && gy >= 0 && gx < lw && gy < lh && on_lattice[static_cast<std::size_t>(gy) * lw + gx];
  };
  auto cellOf = [&](int gx, int gy) { return gy * s * w + gx * s; };
  std::vector<std::vector<int>> rows[3];  // lattice rows gy - 1, gy, gy + 1 (index (gy + 3 + k) % 3)
  auto computeRow = [&](int gy) {
    auto& row = rows[(gy + 3) % 3];
    row.assign(static_cast<std::size_t>(lw), {});
    if (gy < 0 || gy >= lh) return;
    for (int gx = 0; gx < lw; ++gx)
      if (lattice(gx, gy)) view(cellOf(gx, gy), row[static_cast<std::size_t>(gx)]);
  };
  std::vector<std::uint8_t> count(n, 0);
  std::vector<int> count_stamp(n, -1);
  computeRow(-1);
  computeRow(0);
  for (int gy = 0; gy < lh; ++gy) {
    computeRow(gy + 1);
    const auto& here = rows[(gy + 3) % 3];
    for (int gx = 0; gx < lw; ++gx) {
      if (!lattice(gx, gy)) continue;
      const int pc = cellOf(gx, gy);
      const auto& mine = here[static_cast<std::size_t>(gx)];
      const float d0 = dist[static_cast<std::size_t>(pc)];
      if (!opt.robust_views) {
        mark(mine, d0, true);
        continue;
      }
      const std::pair<int, int> nbr[4] = {{gx - 1, gy}, {gx + 1, gy}, {gx, gy - 1}, {gx, gy + 1}};
      std::uint8_t needed = 0;
      for (const auto& [nx, ny] : nbr) {
        if (!lattice(nx, ny)) continue;
        ++needed;
        for (int c : rows[(ny + 3) % 3][static_cast<std::size_t>(nx)]) {
          const auto cu = static_cast<std::size_t>(c);
          if (count_stamp[cu] != pc) {
            count_stamp[cu] = pc;
            count[cu] = 0;
          }
          ++count[cu];
        }
      }
      for (int c : mine) {
        const auto cu = static_cast<std::size_t>(c);
        const std::uint8_t k = count_stamp[cu] == pc ? count[cu] : 0;
        const bool robust = k == needed;
        o.seen[cu] = 1;
        if (robust) {
          o.observable[cu] = 1;
          if (d0 < o.reach_distance[cu]) o.reach_distance[cu] = d0;
        }
      }
    }
  }
  openObservable(o, w, h, static_cast<int>(std::lround(opt.opening / res)), reachable);
  if (!cache_file.empty()) writeCache(cache_file, o);
  finalise(o);
  return o;
}

}  // namespace tmrrt::sim
