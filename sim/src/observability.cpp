#include "tmrrt/sim/observability.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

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

std::uint64_t cacheKey(const World& world, const std::vector<Pose2D>& starts,
                       const LidarParams& lidar, const ObservabilityOptions& opt) {
  const double radius = opt.robot_radius + opt.reach_margin, stride = opt.stride;
  const double range = lidar.range_max, range_min = lidar.range_min;
  std::uint64_t h = 1469598103934665603ull;
  h = fnv(h, &kCacheVersion, sizeof kCacheVersion);
  const auto& r = world.truth().raster();
  h = fnv(h, r.data(), r.size());
  const auto& i = world.info();
  const double robust = opt.robust_views ? 1. : 0.;
  for (double v : {i.resolution, i.origin_x, i.origin_y, radius, range, range_min, stride, robust,
                   opt.opening})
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
  f.read(reinterpret_cast<char*>(o.reach_distance.data()),
         static_cast<std::streamsize>(n * sizeof(float)));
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
  f.write(reinterpret_cast<const char*>(o.reach_distance.data()),
          static_cast<std::streamsize>(cells * sizeof(float)));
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
      o.max_reach_distance =
          std::max(o.max_reach_distance, static_cast<double>(o.reach_distance[i]));
    }
  }
}

// The opening of the pipeline's cleanup (octomap_merge/cleanup.h: 3 x 3 ellipse, cells outside
// the map count as not free) on the observable mask, keeping only what grows back from the cores
// (the eroded mask's 8-connected regions) that hold a reachable pose (finite `reach` [m]). A region
// whose core is cut off from where the robots stand was seen only through a gap narrower than the
// cleanup keeps (a slit, a glass gap, a crack in a SLAM map's wall): no frontier of the cleaned
// merged map leads there. Removed cells lose their reach distance.
void openObservable(Observability& o, int w, int h, int iterations,
                    const std::vector<float>& reach) {
  if (iterations <= 0) return;
  cv::Mat mask(h, w, CV_8U, o.observable.data());
  cv::Mat core;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3));
  cv::erode(mask, core, kernel, cv::Point(-1, -1), iterations, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat labels;
  const int count = cv::connectedComponents(core, labels, 8, CV_32S);
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(count), 0);
  for (std::size_t c = 0; c < reach.size(); ++c) {
    if (!std::isfinite(reach[c])) continue;  // not a reachable pose
    const int label = labels.at<int>(static_cast<int>(c) / w, static_cast<int>(c) % w);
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

/// Progress of a long computation on stderr: nothing for the first 2 s, then a line at most every
/// 5 s ("observable area of 'x' (5000 x 5000 cells): views 37 % after 12 s").
class ProgressLine {
 public:
  ProgressLine(const World& world)
      : prefix_("observable area of '" + world.name() + "' (" + std::to_string(world.width()) +
                " x " + std::to_string(world.height()) + " cells): "),
        start_(std::chrono::steady_clock::now()),
        last_(start_) {}
  void report(const char* phase, double fraction) {
    const auto now = std::chrono::steady_clock::now();
    const double total = std::chrono::duration<double>(now - start_).count();
    if (total < 2. || std::chrono::duration<double>(now - last_).count() < 5.) return;
    last_ = now;
    std::fprintf(stderr, "%s%s %.0f %% after %.0f s\n", prefix_.c_str(), phase, 100. * fraction,
                 total);
  }

 private:
  std::string prefix_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// Memory available to this process [bytes] (MemAvailable: free memory plus what the kernel can
/// reclaim); 0 when unknown.
double availableMemory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0.;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024.;
  const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.;
}

/// Refuse a map whose precomputation would not fit into the memory available, before
/// allocating: about kBytesPerCell per world cell (distances, flags, stamps, the result grids).
void checkMemory(const World& world) {
  constexpr double kBytesPerCell = 32.;
  const double needed = static_cast<double>(world.width()) * world.height() * kBytesPerCell;
  const double available = availableMemory();
  if (available > 0. && needed > available) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "observability: map '%s' has %d x %d cells; its explorable-area precomputation "
                  "needs about %.1f GB, more than the %.1f GB of memory available",
                  world.name().c_str(), world.width(), world.height(), needed / 1e9,
                  available / 1e9);
    throw std::invalid_argument(buf);
  }
}

/// \brief The LiDAR's rays from a cell centre (every beam at every yaw offset), merged into a tree
/// of their common prefixes: one node per distinct run of cells from the origin. Casting every
/// ray of a pose is a walk over the tree that skips the subtree behind each obstacle, so a cell
/// shared by many rays is tested once. A ray from a cell centre crosses the same cells, relative
/// to its origin, from every cell (traverseGrid's arithmetic from x + 0.5 does not depend on x).
class RayTree {
 public:
  /// The tree for `lidar` on a grid of `resolution` [m/cell] and `width` cells a row.
  RayTree(const LidarParams& lidar, double resolution, int width) {
    const int rays = lidar.beams * observabilityYawOffsets(lidar, resolution);
    const double max_t = lidar.range_max / resolution;
    const double min_t = lidar.range_min / resolution;
    std::vector<Building> tree{{0, 0, -1, 0., false, {}}};
    for (int k = 0; k < rays; ++k) {
      int at = -1;
      traverseGrid(0.5, 0.5, std::cos(2. * M_PI * k / rays), std::sin(2. * M_PI * k / rays), max_t,
                   [&](int ix, int iy, double t) {
                     at = at < 0 ? 0 : child(tree, at, ix, iy);
                     auto& node = tree[static_cast<std::size_t>(at)];
                     node.t_max = std::max(node.t_max, t);
                     return true;
                   });
      tree[static_cast<std::size_t>(at)].ends = true;
    }
    flatten(tree, min_t, width);
  }

  /// Half the side of the square around the origin that holds every cell of the tree [cells].
  int reach() const { return reach_; }
  /// Largest distance from the origin's centre to a cell centre of the tree [cells].
  double radius() const { return radius_; }

  /// The cells pose `cell` marks free, each once, as computeObservability's definition says:
  /// a ray marks the cells before the first blocked one, and nothing when that one is closer than
  /// range_min. `stamp` (one entry per world cell) and `call` deduplicate.
  void view(const World& world, int cell, std::vector<int>& out, std::vector<int>& stamp,
            int call) {
    const int w = world.width(), h = world.height();
    const int cx = cell % w, cy = cell / w;
    const bool inside = cx - reach_ >= 0 && cy - reach_ >= 0 && cx + reach_ < w && cy + reach_ < h;
    const std::uint8_t* blocked = world.blockedGrid();
    scratch_.resize(nodes_.size());
    int* const o = scratch_.data();
    int* const st = stamp.data();
    std::size_t count = 0;
    auto add = [&](int c) {  // branch-free: the cell is kept unless it was added already
      o[count] = c;
      count += st[c] != call;
      st[c] = call;
    };
    pending_.clear();
    const Node* const nodes = nodes_.data();
    for (std::size_t i = 0, n = nodes_.size(); i < n;) {
      const Node& node = nodes[i];
      const bool is_blocked = inside ? blocked[static_cast<std::size_t>(cell + node.offset)] != 0
                                     : world.blocked(cx + node.dx, cy + node.dy);
      if (is_blocked) {
        if (node.flags & kLate) validate(node.parent);  // that ray marks the cells before it
        i = static_cast<std::size_t>(node.end);
        continue;
      }
      if (node.flags & kMarks) {
        add(cell + node.offset);
        validate(node.early_above);
      } else {
        pending_.push_back(static_cast<int>(i));
      }
      ++i;
    }
    for (int i : pending_) {  // the free early nodes: marked if a ray through them marks
      auto& valid = valid_[static_cast<std::size_t>(i)];
      if (valid) add(cell + nodes[i].offset);
      valid = 0;
    }
    out.assign(o, o + count);
  }

  /// The distinct (dx, dy) of the tree: the view of a pose with no blocked cell within reach().
  std::vector<std::pair<int, int>> cells() const {
    std::vector<std::pair<int, int>> out;
    for (const Node& n : nodes_) out.emplace_back(n.dx, n.dy);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  /// A node while the tree is built.
  struct Building {
    int dx, dy, parent;
    double t_max;  ///< largest entry parameter of a ray into the cell [cells]
    bool ends;     ///< some ray reaches its full range in this cell
    std::vector<int> children;
  };
  /// Node flags. Late: some ray enters the cell at or beyond range_min, so a ray stopped there
  /// marks the cells before it. Marks: the cell is marked whenever it is reached free (late, or a
  /// ray ends in it). A node without Marks ("early", next to the origin) is marked only when a
  /// ray through it marks: validate() records that.
  static constexpr std::uint8_t kLate = 1, kMarks = 2;
  /// A node in pre-order: its subtree is [index, end).
  struct Node {
    int offset;  ///< dy * width + dx
    int end;
    int parent;
    int early_above;  ///< nearest early ancestor (-1: none)
    int dx, dy;
    std::uint8_t flags;
  };

  static int child(std::vector<Building>& tree, int at, int dx, int dy) {
    for (int c : tree[static_cast<std::size_t>(at)].children)
      if (tree[static_cast<std::size_t>(c)].dx == dx && tree[static_cast<std::size_t>(c)].dy == dy)
        return c;
    tree.push_back({dx, dy, at, 0., false, {}});
    const int c = static_cast<int>(tree.size()) - 1;
    tree[static_cast<std::size_t>(at)].children.push_back(c);
    return c;
  }

  void flatten(const std::vector<Building>& tree, double min_t, int width) {
    std::vector<int> order, stack{0};
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      order.push_back(n);
      const auto& ch = tree[static_cast<std::size_t>(n)].children;
      for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(*it);
    }
    std::vector<int> index(tree.size());
    for (std::size_t i = 0; i < order.size(); ++i)
      index[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
    nodes_.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {  // parents come first
      const Building& b = tree[static_cast<std::size_t>(order[i])];
      Node& n = nodes_[i];
      n.dx = b.dx;
      n.dy = b.dy;
      n.offset = b.dy * width + b.dx;
      n.parent = b.parent < 0 ? -1 : index[static_cast<std::size_t>(b.parent)];
      n.flags = static_cast<std::uint8_t>((b.t_max >= min_t ? kLate : 0) |
                                          (b.t_max >= min_t || b.ends ? kMarks : 0));
      n.early_above = n.parent < 0 ? -1
                      : (nodes_[static_cast<std::size_t>(n.parent)].flags & kMarks)
                          ? nodes_[static_cast<std::size_t>(n.parent)].early_above
                          : n.parent;
      reach_ = std::max({reach_, std::abs(b.dx), std::abs(b.dy)});
      radius_ = std::max(radius_, std::hypot(b.dx, b.dy));
    }
    for (std::size_t i = order.size(); i-- > 0;) {  // children come after
      int e = static_cast<int>(i) + 1;
      for (int c : tree[static_cast<std::size_t>(order[i])].children)
        e = std::max(e, nodes_[static_cast<std::size_t>(index[static_cast<std::size_t>(c)])].end);
      nodes_[i].end = e;
    }
    valid_.assign(nodes_.size(), 0);
  }

  /// A ray through node `i` marks: so do `i` (if early) and its early ancestors.
  void validate(int i) {
    if (i >= 0 && (nodes_[static_cast<std::size_t>(i)].flags & kMarks))
      i = nodes_[static_cast<std::size_t>(i)].early_above;
    while (i >= 0 && !valid_[static_cast<std::size_t>(i)]) {
      valid_[static_cast<std::size_t>(i)] = 1;
      i = nodes_[static_cast<std::size_t>(i)].early_above;
    }
  }

  std::vector<Node> nodes_;
  std::vector<std::uint8_t> valid_;  ///< per early node, during view(); all 0 between calls
  std::vector<int> pending_;         ///< the free early nodes of a view()
  std::vector<int> scratch_;         ///< a view() before it is copied out
  double radius_{0.};
  int reach_{0};
};

/// \brief A run of cells dx in [a, b] on row dy of a view template (offsets from the pose).
struct Run {
  int dy, a, b;
};

/// The rows of a set of (dx, dy) offsets as runs of consecutive dx.
std::vector<Run> rowRuns(std::vector<std::pair<int, int>> cells) {
  std::sort(cells.begin(), cells.end(), [](const auto& p, const auto& q) {
    return std::tie(p.second, p.first) < std::tie(q.second, q.first);
  });
  std::vector<Run> runs;
  for (const auto& [dx, dy] : cells) {
    if (!runs.empty() && runs.back().dy == dy && runs.back().b + 1 == dx)
      ++runs.back().b;
    else
      runs.push_back({dy, dx, dx});
  }
  return runs;
}

/// The template cells that stay in view when the pose moves by each of `shifts` (its lattice
/// neighbours see them too).
std::vector<std::pair<int, int>> robustPart(const std::vector<std::pair<int, int>>& cells,
                                            const std::vector<std::pair<int, int>>& shifts) {
  std::set<std::pair<int, int>> all(cells.begin(), cells.end());
  std::vector<std::pair<int, int>> out;
  for (const auto& c : cells) {
    bool everywhere = true;
    for (const auto& [sx, sy] : shifts)
      everywhere = everywhere && all.count({c.first - sx, c.second - sy});
    if (everywhere) out.push_back(c);
  }
  return out;
}

int floorDiv(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/// \brief A run of consecutive poses of one lattice row whose views are a template clipped to one
/// box: value per lattice column (+infinity outside the run).
struct TemplateRow {
  std::vector<float> value;
  int first{-1}, last{-1};  ///< the run's columns
  int x_lo{0}, x_hi{0};     ///< world columns of the box the views are clipped to
};

/// For every cell c = (cx, row) with cx in the run's box: out[cx] = min(out[cx], value of a pose
/// of the run with c - pose in [a, b] on this row offset), by a sliding-window minimum.
void spreadMinimum(const TemplateRow& row, int s, int a, int b, float* out) {
  const int lw = static_cast<int>(row.value.size());
  const int x0 = std::max(row.x_lo, row.first * s + a), x1 = std::min(row.x_hi, row.last * s + b);
  std::vector<int> window(static_cast<std::size_t>(lw));  // deque of columns, increasing values
  int head = 0, tail = 0, next = row.first;
  auto value = [&](int g) { return row.value[static_cast<std::size_t>(g)]; };
  for (int cx = x0; cx <= x1; ++cx) {
    const int hi = std::min(row.last, floorDiv(cx - a, s)), lo = -floorDiv(b - cx, s);
    for (; next <= hi; ++next) {
      const float v = value(next);
      if (!std::isfinite(v)) continue;
      while (tail > head && value(window[static_cast<std::size_t>(tail - 1)]) >= v) --tail;
      window[static_cast<std::size_t>(tail++)] = next;
    }
    while (tail > head && window[static_cast<std::size_t>(head)] < lo) ++head;
    if (tail > head) out[cx] = std::min(out[cx], value(window[static_cast<std::size_t>(head)]));
  }
}

/// For every cell c = (cx, row) with cx in the run's box: out[cx] = 1 if a pose of the run has
/// c - pose in [a, b].
void spreadAny(const TemplateRow& row, int s, int a, int b, std::uint8_t* out) {
  const int x0 = std::max(row.x_lo, row.first * s + a), x1 = std::min(row.x_hi, row.last * s + b);
  for (int cx = x0; cx <= x1; ++cx) {
    const int hi = std::min(row.last, floorDiv(cx - a, s));
    const int lo = std::max(row.first, -floorDiv(b - cx, s));
    if (hi >= lo) out[cx] = 1;
  }
}

/// \brief The free box of a pose: inclusive cell bounds, kOpen where no wall is within reach.
struct Box {
  static constexpr int kOpen = std::numeric_limits<int>::max();
  int x0{-kOpen}, x1{kOpen}, y0{-kOpen}, y1{kOpen};
  bool operator==(const Box& o) const {
    return x0 == o.x0 && x1 == o.x1 && y0 == o.y0 && y1 == o.y1;
  }
  bool operator!=(const Box& o) const { return !(*this == o); }
};

/// Blocked-cell counts of rectangles of a world (cells outside the map count as blocked), from a
/// summed-area table.
class BlockedCounts {
 public:
  explicit BlockedCounts(const World& world) : w_(world.width()), h_(world.height()) {
    sum_.assign(static_cast<std::size_t>(w_ + 1) * (h_ + 1), 0);
    const std::uint8_t* b = world.blockedGrid();
    for (int y = 0; y < h_; ++y) {
      int row = 0;
      for (int x = 0; x < w_; ++x) {
        row += b[static_cast<std::size_t>(y) * w_ + x] != 0;
        at(x + 1, y + 1) = at(x + 1, y) + row;
      }
    }
  }
  /// Blocked cells of [x0, x1] x [y0, y1] (inclusive; empty when x1 < x0 or y1 < y0).
  long long count(int x0, int y0, int x1, int y1) const {
    if (x1 < x0 || y1 < y0) return 0;
    const long long all = static_cast<long long>(x1 - x0 + 1) * (y1 - y0 + 1);
    const int cx0 = std::max(x0, 0), cy0 = std::max(y0, 0);
    const int cx1 = std::min(x1, w_ - 1), cy1 = std::min(y1, h_ - 1);
    if (cx1 < cx0 || cy1 < cy0) return all;
    const long long inside = static_cast<long long>(cx1 - cx0 + 1) * (cy1 - cy0 + 1);
    const long long blocked =
        get(cx1 + 1, cy1 + 1) - get(cx0, cy1 + 1) - get(cx1 + 1, cy0) + get(cx0, cy0);
    return all - inside + blocked;
  }
  bool allBlocked(int x0, int y0, int x1, int y1) const {
    return count(x0, y0, x1, y1) == static_cast<long long>(x1 - x0 + 1) * (y1 - y0 + 1);
  }

 private:
  int& at(int x, int y) { return sum_[static_cast<std::size_t>(y) * (w_ + 1) + x]; }
  long long get(int x, int y) const { return sum_[static_cast<std::size_t>(y) * (w_ + 1) + x]; }
  int w_, h_;
  std::vector<int> sum_;
};

/// The box of pose (x, y) when its view is the template clipped to it: within `reach` cells of
/// the pose, the cells in the box are all free and the cells just outside its sides are all
/// blocked, and each side is at least `min_t` cells from the pose's centre. Every beam then
/// crosses free cells of the box until it ends or steps onto a side (an obstacle closer than
/// range_min is impossible): the view is the template's cells in the box, exactly. The sides are
/// looked for up to `scan` cells away (beyond reach: the walls of the neighbours' views).
std::optional<Box> templateBox(const World& world, const BlockedCounts& blocked, int x, int y,
                               int reach, int scan, double min_t) {
  Box b;
  auto wall = [&](int sx, int sy) {  // distance to the first blocked cell along (sx, sy), 0 = none
    for (int d = 1; d <= scan; ++d)
      if (world.blocked(x + sx * d, y + sy * d)) return d;
    return 0;
  };
  if (const int d = wall(-1, 0)) b.x0 = x - d + 1;
  if (const int d = wall(1, 0)) b.x1 = x + d - 1;
  if (const int d = wall(0, -1)) b.y0 = y - d + 1;
  if (const int d = wall(0, 1)) b.y1 = y + d - 1;
  // The box within the window [x - reach, x + reach] x [y - reach, y + reach].
  const int wx0 = std::max(b.x0, x - reach), wx1 = std::min(b.x1, x + reach);
  const int wy0 = std::max(b.y0, y - reach), wy1 = std::min(b.y1, y + reach);
  if (blocked.count(wx0, wy0, wx1, wy1) != 0) return std::nullopt;
  const double cx = x + 0.5, cy = y + 0.5;
  // A side within the window must be a wall along the whole window, far enough.
  if (b.x0 != -Box::kOpen && b.x0 - 1 >= x - reach &&
      (cx - b.x0 < min_t || !blocked.allBlocked(b.x0 - 1, wy0, b.x0 - 1, wy1)))
    return std::nullopt;
  if (b.x1 != Box::kOpen && b.x1 + 1 <= x + reach &&
      (b.x1 + 1 - cx < min_t || !blocked.allBlocked(b.x1 + 1, wy0, b.x1 + 1, wy1)))
    return std::nullopt;
  if (b.y0 != -Box::kOpen && b.y0 - 1 >= y - reach &&
      (cy - b.y0 < min_t || !blocked.allBlocked(wx0, b.y0 - 1, wx1, b.y0 - 1)))
    return std::nullopt;
  if (b.y1 != Box::kOpen && b.y1 + 1 <= y + reach &&
      (b.y1 + 1 - cy < min_t || !blocked.allBlocked(wx0, b.y1 + 1, wx1, b.y1 + 1)))
    return std::nullopt;
  return b;
}

/// `b` as it clips views within `limit` cells of (x, y): farther sides clip nothing there.
Box within(const Box& b, int x, int y, int limit) {
  Box n = b;
  if (b.x0 != -Box::kOpen && x - (b.x0 - 1) > limit) n.x0 = -Box::kOpen;
  if (b.x1 != Box::kOpen && b.x1 + 1 - x > limit) n.x1 = Box::kOpen;
  if (b.y0 != -Box::kOpen && y - (b.y0 - 1) > limit) n.y0 = -Box::kOpen;
  if (b.y1 != Box::kOpen && b.y1 + 1 - y > limit) n.y1 = Box::kOpen;
  return n;
}

/// The lattice neighbours of a pose, one stride away; bit k of a neighbour mask is entry k.
constexpr std::pair<int, int> kNeighbourSteps[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};

/// \brief The pose lattice: every s-th cell in x and y; its poses are the reachable ones.
struct Lattice {
  int w{0}, h{0}, s{1}, lw{0}, lh{0};
  std::vector<std::uint8_t> reachable;  ///< per lattice pose

  Lattice(int width, int height, int stride)
      : w(width),
        h(height),
        s(stride),
        lw((width + stride - 1) / stride),
        lh((height + stride - 1) / stride),
        reachable(static_cast<std::size_t>(lw) * lh, 0) {}
  std::size_t index(int gx, int gy) const { return static_cast<std::size_t>(gy) * lw + gx; }
  bool on(int gx, int gy) const {
    return gx >= 0 && gy >= 0 && gx < lw && gy < lh && reachable[index(gx, gy)];
  }
  int cell(int gx, int gy) const { return gy * s * w + gx * s; }
};

/// Shortest path length [m] from the nearest start to every cell whose disc of `clearance` [m] is
/// collision-free, 8-connected (infinity elsewhere); marks the lattice's reachable poses. A bucket
/// queue (Dial) with buckets narrower than the shortest step: a cell's distance is final when its
/// bucket comes up, the same distances a binary heap would settle (float addition is monotone),
/// in O(1) per cell.
std::vector<float> reachablePoses(const World& world, const std::vector<int>& start_cells,
                                  double clearance, Lattice& lattice, ProgressLine& progress) {
  const int w = world.width(), h = world.height(), s = lattice.s;
  const auto n = static_cast<std::size_t>(w) * h;
  const double res = world.resolution();
  std::vector<float> dist(n, std::numeric_limits<float>::infinity());
  std::vector<std::int8_t> ok(n, -1);  // -1 not tested, 0 collides, 1 free
  auto free_pose = [&](int i) {
    auto& v = ok[static_cast<std::size_t>(i)];
    if (v < 0) {
      const auto c = world.truth().cellToWorld(i % w, i / w);
      v = !world.blocked(i % w, i / w) && !world.discCollides(c.x(), c.y(), clearance);
    }
    return v == 1;
  };
  const float step = static_cast<float>(res), diagonal = static_cast<float>(res * std::sqrt(2.));
  const double width = 0.99 * step;                            // [m] of one bucket
  std::vector<std::vector<std::pair<float, int>>> buckets(4);  // > diagonal / width + 1, a ring
  std::size_t pending = 0, settled = 0;
  for (int st : start_cells) {
    dist[static_cast<std::size_t>(st)] = 0.f;
    buckets[0].push_back({0.f, st});
    ++pending;
  }
  std::vector<std::pair<float, int>> current;
  for (std::size_t b = 0; pending > 0; ++b) {
    current.swap(buckets[b % buckets.size()]);
    pending -= current.size();
    for (const auto& [d, i] : current) {
      if (d > dist[static_cast<std::size_t>(i)]) continue;
      if (++settled % 65536 == 0)
        progress.report("reachable poses", static_cast<double>(settled) / n);
      const int cx = i % w, cy = i / w;
      if (cx % s == 0 && cy % s == 0) lattice.reachable[lattice.index(cx / s, cy / s)] = 1;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy) continue;
          const int nx = cx + dx, ny = cy + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int ni = ny * w + nx;
          if (!free_pose(ni)) continue;
          const float nd = d + ((dx && dy) ? diagonal : step);
          if (nd < dist[static_cast<std::size_t>(ni)]) {
            dist[static_cast<std::size_t>(ni)] = nd;
            buckets[static_cast<std::size_t>(nd / width) % buckets.size()].push_back({nd, ni});
            ++pending;
          }
        }
    }
    current.clear();
  }
  return dist;
}

/// \brief The template poses: their view is the tree's whole template clipped to a box
/// (templateBox), and with robust views their lattice neighbours' views are clipped to the same
/// box (within reach + s of them). Their views are not cast: the template, shifted to each of
/// them, is spread over the map row by row.
struct TemplatePoses {
  /// Per lattice pose: 0 = its view is cast; else 1 + the mask of its lattice neighbours.
  std::vector<std::uint8_t> kind;
  std::vector<Box> boxes;  ///< per template pose: the box its view is clipped to

  bool has(const Lattice& l, int gx, int gy) const {
    return !kind.empty() && l.on(gx, gy) && kind[l.index(gx, gy)] != 0;
  }
};

TemplatePoses findTemplatePoses(const World& world, const Lattice& l, int reach, double min_t,
                                bool robust_views) {
  TemplatePoses t;
  t.kind.assign(static_cast<std::size_t>(l.lw) * l.lh, 0);
  t.boxes.resize(t.kind.size());
  const BlockedCounts blocked(world);
  std::vector<std::uint8_t> boxed(t.kind.size(), 0);
  for (int gy = 0; gy < l.lh; ++gy)
    for (int gx = 0; gx < l.lw; ++gx) {
      if (!l.on(gx, gy)) continue;
      const auto b = templateBox(world, blocked, gx * l.s, gy * l.s, reach, reach + 2 * l.s, min_t);
      if (!b) continue;
      t.boxes[l.index(gx, gy)] = *b;
      boxed[l.index(gx, gy)] = 1;
    }
  for (int gy = 0; gy < l.lh; ++gy)
    for (int gx = 0; gx < l.lw; ++gx) {
      const std::size_t i = l.index(gx, gy);
      if (!boxed[i]) continue;
      const Box mine = within(t.boxes[i], gx * l.s, gy * l.s, reach + l.s);
      bool same = true;
      int neighbours = 0;
      for (int k = 0; k < 4 && robust_views; ++k) {
        const int nx = gx + kNeighbourSteps[k].first, ny = gy + kNeighbourSteps[k].second;
        if (!l.on(nx, ny)) continue;
        neighbours |= 1 << k;
        const std::size_t j = l.index(nx, ny);
        same = same && boxed[j] && within(t.boxes[j], gx * l.s, gy * l.s, reach + l.s) == mine;
      }
      t.kind[i] = same ? static_cast<std::uint8_t>(1 + neighbours) : 0;
    }
  for (int gy = 0; gy < l.lh; ++gy)
    for (int gx = 0; gx < l.lw; ++gx) {
      const std::size_t i = l.index(gx, gy);
      if (t.kind[i]) t.boxes[i] = within(t.boxes[i], gx * l.s, gy * l.s, reach + l.s);
    }
  return t;
}

/// \brief What the poses' views mark into the result.
struct Marker {
  Observability& o;
  /// Every cell of `cells` is seen; with `observable` also observable, reached at `d0` [m].
  void mark(const std::vector<int>& cells, float d0, bool observable) {
    for (int c : cells) {
      const auto cu = static_cast<std::size_t>(c);
      o.seen[cu] = 1;
      if (!observable) continue;
      o.observable[cu] = 1;
      if (d0 < o.reach_distance[cu]) o.reach_distance[cu] = d0;
    }
  }
};

/// Cast the views of the lattice poses that are not template poses and mark what they see; with
/// robust views a cell counts only if the pose's lattice neighbours see it too. The views are cast
/// row by row, three lattice rows kept (a template pose's view only when a neighbour needs it).
void castPoses(const Lattice& l, const TemplatePoses& templates, bool robust_views,
               const std::vector<float>& dist,
               const std::function<void(int, std::vector<int>&)>& view, Observability& o,
               ProgressLine& progress) {
  auto needsView = [&](int gx, int gy) {
    if (!l.on(gx, gy)) return false;
    if (!templates.has(l, gx, gy)) return true;
    if (!robust_views) return false;
    for (const auto& [sx, sy] : kNeighbourSteps)
      if (l.on(gx + sx, gy + sy) && !templates.has(l, gx + sx, gy + sy)) return true;
    return false;
  };
  std::vector<std::vector<int>> rows[3];  // lattice rows gy - 1, gy, gy + 1 at (gy + 3 + k) % 3
  auto computeRow = [&](int gy) {
    auto& row = rows[(gy + 3) % 3];
    row.assign(static_cast<std::size_t>(l.lw), {});
    if (gy < 0 || gy >= l.lh) return;
    for (int gx = 0; gx < l.lw; ++gx)
      if (needsView(gx, gy)) view(l.cell(gx, gy), row[static_cast<std::size_t>(gx)]);
  };
  const auto n = o.seen.size();
  std::vector<std::uint8_t> count(n, 0);
  std::vector<int> count_stamp(n, -1);
  Marker marker{o};
  computeRow(-1);
  computeRow(0);
  for (int gy = 0; gy < l.lh; ++gy) {
    progress.report("views", static_cast<double>(gy) / l.lh);
    computeRow(gy + 1);
    const auto& here = rows[(gy + 3) % 3];
    for (int gx = 0; gx < l.lw; ++gx) {
      if (!l.on(gx, gy) || templates.has(l, gx, gy)) continue;
      const int pc = l.cell(gx, gy);
      const auto& mine = here[static_cast<std::size_t>(gx)];
      const float d0 = dist[static_cast<std::size_t>(pc)];
      if (!robust_views) {
        marker.mark(mine, d0, true);
        continue;
      }
      std::uint8_t needed = 0;
      for (const auto& [sx, sy] : kNeighbourSteps) {
        const int nx = gx + sx, ny = gy + sy;
        if (!l.on(nx, ny)) continue;
        ++needed;
        for (int c : rows[(ny + 3) % 3][static_cast<std::size_t>(nx)]) {
          const auto cu = static_cast<std::size_t>(c);
          const bool fresh = count_stamp[cu] != pc;  // branch-free: the count restarts per pose
          count[cu] = static_cast<std::uint8_t>(fresh ? 1 : count[cu] + 1);
          count_stamp[cu] = pc;
        }
      }
      for (int c : mine) {
        const auto cu = static_cast<std::size_t>(c);
        const std::uint8_t k = count_stamp[cu] == pc ? count[cu] : 0;
        const bool robust = k == needed;
        o.seen[cu] = 1;
        o.observable[cu] |= static_cast<std::uint8_t>(robust);
        const float r = o.reach_distance[cu];
        o.reach_distance[cu] = robust && d0 < r ? d0 : r;
      }
    }
  }
}

/// The template poses' views: each sees the template in its box (seen) and the template's robust
/// part for its lattice neighbours (observable, reached at the pose's distance). Runs of poses of
/// one lattice row with one box and the same neighbours are spread together.
void spreadTemplatePoses(const Lattice& l, const TemplatePoses& templates,
                         const std::vector<std::pair<int, int>>& whole,
                         const std::vector<float>& dist, Observability& o, ProgressLine& progress) {
  const std::vector<Run> seen_runs = rowRuns(whole);
  std::vector<Run> observable_runs[16];  // per neighbour mask, when needed
  bool have_runs[16] = {};
  auto observableRuns = [&](int neighbours) -> const std::vector<Run>& {
    if (!have_runs[neighbours]) {
      std::vector<std::pair<int, int>> shifts;
      for (int k = 0; k < 4; ++k)
        if (neighbours & (1 << k))
          shifts.emplace_back(kNeighbourSteps[k].first * l.s, kNeighbourSteps[k].second * l.s);
      observable_runs[neighbours] = rowRuns(robustPart(whole, shifts));
      have_runs[neighbours] = true;
    }
    return observable_runs[neighbours];
  };
  const int s = l.s, w = l.w, h = l.h;
  TemplateRow row;
  row.value.assign(static_cast<std::size_t>(l.lw), std::numeric_limits<float>::infinity());
  for (int gy = 0; gy < l.lh; ++gy) {
    progress.report("template views", static_cast<double>(gy) / l.lh);
    for (int gx = 0; gx < l.lw;) {
      if (!templates.has(l, gx, gy)) {
        ++gx;
        continue;
      }
      const Box& box = templates.boxes[l.index(gx, gy)];
      const std::uint8_t kind = templates.kind[l.index(gx, gy)];
      row.first = gx;
      for (; gx < l.lw && templates.kind[l.index(gx, gy)] == kind &&
             templates.boxes[l.index(gx, gy)] == box;
           ++gx)
        row.value[static_cast<std::size_t>(gx)] = dist[static_cast<std::size_t>(l.cell(gx, gy))];
      row.last = gx - 1;
      row.x_lo = std::max(box.x0, 0);
      row.x_hi = std::min(box.x1, w - 1);
      const int y_lo = std::max(box.y0, 0), y_hi = std::min(box.y1, h - 1);
      for (const Run& r : seen_runs) {
        const int cy = gy * s + r.dy;
        if (cy >= y_lo && cy <= y_hi)
          spreadAny(row, s, r.a, r.b, o.seen.data() + static_cast<std::size_t>(cy) * w);
      }
      for (const Run& r : observableRuns(kind - 1)) {
        const int cy = gy * s + r.dy;
        if (cy >= y_lo && cy <= y_hi)
          spreadMinimum(row, s, r.a, r.b,
                        o.reach_distance.data() + static_cast<std::size_t>(cy) * w);
      }
      for (int g = row.first; g <= row.last; ++g)
        row.value[static_cast<std::size_t>(g)] = std::numeric_limits<float>::infinity();
    }
  }
  for (std::size_t i = 0; i < o.observable.size(); ++i)
    if (std::isfinite(o.reach_distance[i])) o.observable[i] = 1;
}

}  // namespace

int observabilityYawOffsets(const LidarParams& lidar, double resolution) {
  const double spacing =
      2. * M_PI / lidar.beams * lidar.range_max;  // [m] between beams at full range
  return std::max(1, static_cast<int>(std::ceil(spacing / (0.5 * resolution) - 1e-9)));
}

Observability computeObservability(const World& world, const std::vector<Pose2D>& starts,
                                   double radius, double sensor_range, double stride,
                                   const std::string& cache_dir) {
  LidarParams lidar;
  lidar.range_max = sensor_range;
  return computeObservability(world, starts, radius, lidar, stride, cache_dir);
}

Observability computeObservability(const World& world, const std::vector<Pose2D>& starts,
                                   double radius, const LidarParams& lidar, double stride,
                                   const std::string& cache_dir, double reach_margin) {
  ObservabilityOptions opt;
  opt.robot_radius = radius;
  opt.reach_margin = reach_margin;
  opt.stride = stride;
  opt.cache_dir = cache_dir;
  return computeObservability(world, starts, lidar, opt);
}

Observability computeObservability(const World& world, const std::vector<Pose2D>& starts,
                                   const LidarParams& lidar, const ObservabilityOptions& opt) {
  const std::pair<const char*, double> checked[] = {{"robot_radius", opt.robot_radius},
                                                    {"reach_margin", opt.reach_margin},
                                                    {"stride", opt.stride},
                                                    {"opening", opt.opening}};
  for (const auto& [key, v] : checked)
    if (!std::isfinite(v) || v < 0.)
      throw std::invalid_argument(std::string("observability: ") + key +
                                  " must be finite and >= 0");
  const int w = world.width(), h = world.height();
  const auto n = static_cast<std::size_t>(w) * h;
  const double res = world.resolution();
  std::vector<int> start_cells;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto c = world.truth().worldToCell(starts[i].x, starts[i].y);
    if (!c || world.discCollides(starts[i].x, starts[i].y, opt.robot_radius))
      throw std::invalid_argument("starts[" + std::to_string(i) +
                                  "] is outside the map or in collision in world '" + world.name() +
                                  "'");
    start_cells.push_back(c->y * w + c->x);
  }
  Observability o;
  std::string cache_file;
  if (!opt.cache_dir.empty()) {
    std::ostringstream name;
    name << opt.cache_dir << "/observable_" << world.name() << "_" << std::hex
         << cacheKey(world, starts, lidar, opt) << ".bin";
    cache_file = name.str();
    if (readCache(cache_file, n, o)) {
      finalise(o);
      return o;
    }
  }
  checkMemory(world);
  ProgressLine progress(world);
  Lattice lattice(w, h, std::max(1, static_cast<int>(std::lround(opt.stride / res))));
  const std::vector<float> dist =
      reachablePoses(world, start_cells, opt.robot_radius + opt.reach_margin, lattice, progress);
  RayTree tree(lidar, res, w);
  o.observable.assign(n, 0);
  o.seen.assign(n, 0);
  o.reach_distance.assign(n, std::numeric_limits<float>::infinity());
  std::vector<int> stamp(n, -1);
  int calls = 0;
  const std::function<void(int, std::vector<int>&)> view = [&](int cell, std::vector<int>& out) {
    tree.view(world, cell, out, stamp, calls++);
  };
  // The start poses' own views count as they are (the robots stand there).
  std::vector<int> cells;
  Marker marker{o};
  for (int st : start_cells) {
    view(st, cells);
    marker.mark(cells, 0.f, true);
  }
  const TemplatePoses templates = opt.exhaustive
                                      ? TemplatePoses{}
                                      : findTemplatePoses(world, lattice, tree.reach(),
                                                          lidar.range_min / res, opt.robust_views);
  castPoses(lattice, templates, opt.robust_views, dist, view, o, progress);
  if (!opt.exhaustive) spreadTemplatePoses(lattice, templates, tree.cells(), dist, o, progress);
  openObservable(o, w, h, static_cast<int>(std::lround(opt.opening / res)), dist);
  if (!cache_file.empty()) writeCache(cache_file, o);
  finalise(o);
  return o;
}

}  // namespace tmrrt::sim
