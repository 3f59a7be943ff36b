#include "tmrrt/sim/layout_generator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "layout_plan.h"

namespace tmrrt::sim {

using layout::Box;
using layout::Plan;
using layout::Rng;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDoorProtection = 0.4;     // [m] around doors no scan artefact is drawn
constexpr double kMinUnreachedArea = 0.25;  // [m^2] of disc centres: a region worth reaching
constexpr int kMaxDraws = 4;                // plans drawn before unreachable regions are sealed

constexpr std::int8_t kUnknown = -1, kFree = 0, kOccupied = 100;
enum Label : std::uint8_t { kNone = 0, kFloor = 1, kDoor = 2, kBlock = 3 };

const int kDx4[4] = {1, -1, 0, 0}, kDy4[4] = {0, 0, 1, -1};

// --- geometry of the drawing -------------------------------------------------------------------

/// \brief Where the plan goes on the map: rotated by `angle` about the plan's centre and moved so
/// that it sits `margin` [m] inside the map.
struct Frame {
  double res{0.05};                                         ///< [m/cell]
  double angle{0.};                                         ///< [rad]
  Eigen::Vector2d plan_centre{0., 0.}, map_centre{0., 0.};  ///< [m]
  int width{0}, height{0};                                  ///< map size [cells]
  double cos_a{1.}, sin_a{0.};                              ///< of the angle

  Eigen::Vector2d toMap(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d d = q - plan_centre;
    return map_centre +
           Eigen::Vector2d(cos_a * d.x() - sin_a * d.y(), sin_a * d.x() + cos_a * d.y());
  }
  Eigen::Vector2d toPlan(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - map_centre;
    return plan_centre +
           Eigen::Vector2d(cos_a * d.x() + sin_a * d.y(), -sin_a * d.x() + cos_a * d.y());
  }
};

Frame makeFrame(const Box& bounds, double res, double angle, double margin) {
  Frame f;
  f.res = res;
  f.angle = angle;
  f.cos_a = std::cos(angle);
  f.sin_a = std::sin(angle);
  f.plan_centre = bounds.centre();
  const double c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
  const double w = c * bounds.width() + s * bounds.height() + 2. * margin;
  const double h = s * bounds.width() + c * bounds.height() + 2. * margin;
  f.width = static_cast<int>(std::ceil(w / res - 1e-6));
  f.height = static_cast<int>(std::ceil(h / res - 1e-6));
  f.map_centre = {margin + (c * bounds.width() + s * bounds.height()) / 2.,
                  margin + (s * bounds.width() + c * bounds.height()) / 2.};
  return f;
}

// --- the canvas: cells being drawn -------------------------------------------------------------

/// \brief The map being drawn: cell states plus which cells are doors (and near them).
struct Canvas {
  int w{0}, h{0};
  double res{0.05};
  std::vector<std::int8_t> cells;     ///< -1 / 0 / 100, row-major from the bottom row
  std::vector<std::uint8_t> label;    ///< Label of the plan at each cell
  std::vector<std::uint8_t> protect;  ///< 1: within kDoorProtection of a door

  bool in(int x, int y) const { return x >= 0 && y >= 0 && x < w && y < h; }
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * w + x; }
  std::int8_t get(int x, int y) const { return in(x, y) ? cells[at(x, y)] : kUnknown; }
  bool isFree(int x, int y) const { return get(x, y) == kFree; }
  bool isOccupied(int x, int y) const { return get(x, y) == kOccupied; }
  /// Not within 2 cells of the map edge (the edge ring never becomes free).
  bool inner(int x, int y) const { return x >= 2 && y >= 2 && x < w - 2 && y < h - 2; }
  Eigen::Vector2d centre(int x, int y) const { return {(x + 0.5) * res, (y + 0.5) * res}; }
};

/// Is any cell of `mask` within `k` cells (Chebyshev) of each cell? Separable running counts.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& mask, int w, int h, int k) {
  std::vector<std::uint8_t> rows(mask.size(), 0), out(mask.size(), 0);
  for (int y = 0; y < h; ++y) {
    int count = 0;
    const std::size_t r = static_cast<std::size_t>(y) * w;
    for (int x = 0; x < std::min(k, w); ++x) count += mask[r + x];
    for (int x = 0; x < w; ++x) {
      if (x + k < w) count += mask[r + x + k];
      if (x - k - 1 >= 0) count -= mask[r + x - k - 1];
      rows[r + x] = count > 0;
    }
  }
  // Columns: a running count per column, updated row by row (cache friendly).
  std::vector<int> count(static_cast<std::size_t>(w), 0);
  auto add_row = [&](int y, int sign) {
    const std::uint8_t* row = rows.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) count[static_cast<std::size_t>(x)] += sign * row[x];
  };
  for (int y = 0; y < std::min(k, h); ++y) add_row(y, 1);
  for (int y = 0; y < h; ++y) {
    if (y + k < h) add_row(y + k, 1);
    if (y - k - 1 >= 0) add_row(y - k - 1, -1);
    std::uint8_t* o = out.data() + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) o[x] = count[static_cast<std::size_t>(x)] > 0;
  }
  return out;
}

/// The plan's labels on an axis-aligned grid at `res` whose cell (0, 0) has its corner at the
/// plan's lower-left bound.
std::vector<std::uint8_t> rasterisePlan(const Plan& plan, const Box& bounds, double res, int& pw,
                                        int& ph) {
  pw = static_cast<int>(std::lround(bounds.width() / res));
  ph = static_cast<int>(std::lround(bounds.height() / res));
  std::vector<std::uint8_t> g(static_cast<std::size_t>(pw) * ph, kNone);
  auto paint = [&](const Box& b, std::uint8_t v) {
    const int x0 = static_cast<int>(std::lround((b.x0 - bounds.x0) / res));
    const int x1 = static_cast<int>(std::lround((b.x1 - bounds.x0) / res));
    const int y0 = static_cast<int>(std::lround((b.y0 - bounds.y0) / res));
    const int y1 = static_cast<int>(std::lround((b.y1 - bounds.y0) / res));
    for (int y = std::max(0, y0); y < std::min(ph, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(pw, x1); ++x)
        g[static_cast<std::size_t>(y) * pw + x] = v;
  };
  for (const Box& b : plan.floors) paint(b, kFloor);
  for (const Box& b : plan.doors) paint(b, kDoor);
  for (const Box& b : plan.blocks) paint(b, kBlock);
  return g;
}

/// Draw the plan on the map through the frame (nearest cell of the plan grid for each map cell),
/// then the walls: unknown cells within `wall_cells` of the floor.
Canvas drawPlan(const Plan& plan, const Frame& f, int wall_cells) {
  const Box bounds = plan.bounds();
  int pw = 0, ph = 0;
  const auto g = rasterisePlan(plan, bounds, f.res, pw, ph);
  Canvas c;
  c.w = f.width;
  c.h = f.height;
  c.res = f.res;
  c.cells.assign(static_cast<std::size_t>(c.w) * c.h, kUnknown);
  c.label.assign(c.cells.size(), kNone);
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      const Eigen::Vector2d q = f.toPlan(c.centre(x, y));
      const int i = static_cast<int>(std::floor((q.x() - bounds.x0) / f.res));
      const int j = static_cast<int>(std::floor((q.y() - bounds.y0) / f.res));
      if (i < 0 || j < 0 || i >= pw || j >= ph) continue;
      const std::uint8_t l = g[static_cast<std::size_t>(j) * pw + i];
      c.label[c.at(x, y)] = l;
      if (l == kFloor || l == kDoor) c.cells[c.at(x, y)] = kFree;
      if (l == kBlock) c.cells[c.at(x, y)] = kOccupied;
    }
  std::vector<std::uint8_t> floor(c.cells.size()), doors(c.cells.size());
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    floor[i] = c.cells[i] == kFree;
    doors[i] = c.label[i] == kDoor;
  }
  const auto near_floor = dilate(floor, c.w, c.h, wall_cells);
  for (std::size_t i = 0; i < c.cells.size(); ++i)
    if (c.cells[i] == kUnknown && near_floor[i]) c.cells[i] = kOccupied;
  const int guard = static_cast<int>(std::ceil(kDoorProtection / f.res));
  c.protect = dilate(doors, c.w, c.h, guard);
  return c;
}

/// Wall over every free cell of the map's edge ring (the edge is never free).
void closeEdge(Canvas& c) {
  for (int x = 0; x < c.w; ++x)
    for (int y : {0, c.h - 1})
      if (c.isFree(x, y)) c.cells[c.at(x, y)] = kOccupied;
  for (int y = 0; y < c.h; ++y)
    for (int x : {0, c.w - 1})
      if (c.isFree(x, y)) c.cells[c.at(x, y)] = kOccupied;
}

/// Distance [cells] from each cell's centre to the nearest non-free cell's centre (outside the map
/// counts as non-free).
cv::Mat freeDistance(const Canvas& c) {
  cv::Mat src(c.h + 2, c.w + 2, CV_8U, cv::Scalar(0));
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x)
      if (c.cells[c.at(x, y)] == kFree) src.at<std::uint8_t>(y + 1, x + 1) = 255;
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return dist;
}

float distanceAt(const cv::Mat& d, int x, int y) {
  return d.at<float>(y + 1, x + 1);
}

// --- scan style --------------------------------------------------------------------------------

/// Unknown cells connected to the map's edge through unknown cells: outside the building.
std::vector<std::uint8_t> exteriorMask(const Canvas& c) {
  std::vector<std::uint8_t> ext(c.cells.size(), 0);
  std::vector<int> queue;
  auto push = [&](int x, int y) {
    if (!c.in(x, y) || ext[c.at(x, y)] || c.cells[c.at(x, y)] != kUnknown) return;
    ext[c.at(x, y)] = 1;
    queue.push_back(static_cast<int>(c.at(x, y)));
  };
  for (int x = 0; x < c.w; ++x) push(x, 0), push(x, c.h - 1);
  for (int y = 0; y < c.h; ++y) push(0, y), push(c.w - 1, y);
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int x = queue[q] % c.w, y = queue[q] / c.w;
    for (int k = 0; k < 4; ++k) push(x + kDx4[k], y + kDy4[k]);
  }
  return ext;
}

/// The one 4-neighbour direction of (x, y) whose cell passes `test`; -1 if none or several.
template <typename Test>
int soleDirection(int x, int y, Test test) {
  int dir = -1;
  for (int k = 0; k < 4; ++k)
    if (test(x + kDx4[k], y + kDy4[k])) {
      if (dir >= 0) return -1;
      dir = k;
    }
  return dir;
}

/// \brief Draws the artefacts of a laser-scan map onto a canvas.
class ScanArtist {
 public:
  ScanArtist(Canvas& canvas, Rng& rng) : c_(canvas), rng_(rng) {}

  /// Bumps and dents of 1-2 cells along the walls, about one per 0.5-1 m of wall face.
  void roughenWalls(ScanArtefacts& out);
  /// Occupied specks of 1-4 cells in open free space (0.8 m from anything not free, 1 m apart),
  /// one per 6-12 m^2 of `floor_area` [m^2].
  void addSpecks(double floor_area, ScanArtefacts& out);
  /// Free specks and window leaks (rays) outside the outer walls, gaps through them with rays.
  void addOutsideLeaks(ScanArtefacts& out);

 private:
  bool tryBump(int x, int y, int n);
  bool tryDent(int x, int y, int n);
  /// Outer wall cells: occupied with exactly one exterior 4-neighbour (returned as direction).
  std::vector<std::pair<int, int>> outerWall(const std::vector<std::uint8_t>& ext) const;
  /// Mark exterior cells free along a ray from `from` [m] in direction `dir` for `length` [m];
  /// returns the cells marked. With `hit`, the cell after the last one becomes occupied.
  int castLeak(const std::vector<std::uint8_t>& ext, Eigen::Vector2d from,
               const Eigen::Vector2d& dir, double length, bool hit);
  /// Carve a gap of `width` cells through the outer wall at (x, y) (outward direction n) and
  /// cast rays through it; false if the wall there is not a plain outer wall.
  bool carveGap(const std::vector<std::uint8_t>& ext, int x, int y, int n, int width);
  /// The wall cells from the outer face (x, y) (exterior in direction n) inward to the first free
  /// cell; empty if (x, y) is not an outer face, the wall is thicker than `max` cells, or it
  /// ends elsewhere than in free space.
  std::vector<int> wallLine(const std::vector<std::uint8_t>& ext, int x, int y, int n,
                            int max) const;

  Canvas& c_;
  Rng& rng_;
};

bool ScanArtist::tryBump(int x, int y, int n) {
  const int nx = kDx4[n], ny = kDy4[n], tx = -ny, ty = nx;
  const int width = rng_.integer(1, 3), depth = rng_.integer(1, 2);
  const int passage = depth + static_cast<int>(std::ceil(0.9 / c_.res));  // keep 0.9 m open
  for (int k = 1; k <= passage; ++k)
    for (int m = 0; m < width; ++m)
      if (!c_.isFree(x + nx * k + tx * m, y + ny * k + ty * m)) return false;
  for (int m = 0; m < width; ++m) {
    if (!c_.isOccupied(x + tx * m, y + ty * m)) return false;  // the wall goes on beside it
    for (int k = 1; k <= depth; ++k)
      if (c_.protect[c_.at(x + nx * k + tx * m, y + ny * k + ty * m)]) return false;
  }
  for (int m = 0; m < width; ++m)
    for (int k = 1; k <= depth; ++k)
      c_.cells[c_.at(x + nx * k + tx * m, y + ny * k + ty * m)] = kOccupied;
  return true;
}

bool ScanArtist::tryDent(int x, int y, int n) {
  const int nx = kDx4[n], ny = kDy4[n], tx = -ny, ty = nx;
  const int width = rng_.integer(1, 3), depth = rng_.integer(1, 2);
  // The dent and a backing row behind it must be wall, the row after that not free, so the
  // wall stays closed (no free cells touching across it, not even diagonally).
  for (int m = -1; m <= width; ++m) {
    for (int k = 0; k <= depth; ++k) {
      const int cx = x + tx * m - nx * k, cy = y + ty * m - ny * k;
      if (!c_.isOccupied(cx, cy) || c_.protect[c_.at(cx, cy)]) return false;
    }
    const int bx = x + tx * m - nx * (depth + 1), by = y + ty * m - ny * (depth + 1);
    if (c_.get(bx, by) == kFree) return false;
  }
  for (int m = 0; m < width; ++m)
    for (int k = 0; k < depth; ++k)
      c_.cells[c_.at(x + tx * m - nx * k, y + ty * m - ny * k)] = kFree;
  return true;
}

void ScanArtist::roughenWalls(ScanArtefacts& out) {
  const double p = c_.res / rng_.uniform(0.5, 1.0);  // chance per wall cell: one per 0.5-1 m
  for (int y = 1; y < c_.h - 1; ++y)
    for (int x = 1; x < c_.w - 1; ++x) {
      if (!c_.isOccupied(x, y) || c_.protect[c_.at(x, y)]) continue;
      const int n = soleDirection(x, y, [&](int u, int v) { return c_.isFree(u, v); });
      if (n < 0 || !rng_.chance(p)) continue;
      if (rng_.chance(0.6)) {
        out.bumps += tryBump(x, y, n);
      } else {
        out.dents += tryDent(x, y, n);
      }
    }
}

void ScanArtist::addSpecks(double floor_area, ScanArtefacts& out) {
  const cv::Mat dist = freeDistance(c_);
  std::vector<int> open;  // free cells 0.8 m or more from anything not free
  const float need = static_cast<float>(0.8 / c_.res);
  for (int y = 0; y < c_.h; ++y)
    for (int x = 0; x < c_.w; ++x)
      if (distanceAt(dist, x, y) >= need && !c_.protect[c_.at(x, y)])
        open.push_back(static_cast<int>(c_.at(x, y)));
  if (open.empty()) return;
  const int count = static_cast<int>(floor_area / rng_.uniform(6., 12.));
  std::vector<Eigen::Vector2d> placed;
  for (int k = 0; k < count; ++k) {
    const int i =
        open[static_cast<std::size_t>(rng_.integer(0, static_cast<int>(open.size()) - 1))];
    const int x = i % c_.w, y = i / c_.w;
    const int sx = rng_.chance(0.5) ? 1 : 2, sy = rng_.chance(0.5) ? 1 : 2;  // [cells]
    bool ok = true;
    for (const auto& p : placed) ok = ok && (p - c_.centre(x, y)).norm() >= 1.0;
    for (int v = 0; v < sy && ok; ++v)
      for (int u = 0; u < sx && ok; ++u) ok = c_.isFree(x + u, y + v);
    if (!ok) continue;
    for (int v = 0; v < sy; ++v)
      for (int u = 0; u < sx; ++u) c_.cells[c_.at(x + u, y + v)] = kOccupied;
    placed.push_back(c_.centre(x, y));
    ++out.specks;
  }
}

std::vector<std::pair<int, int>> ScanArtist::outerWall(const std::vector<std::uint8_t>& ext) const {
  std::vector<std::pair<int, int>> out;
  for (int y = 2; y < c_.h - 2; ++y)
    for (int x = 2; x < c_.w - 2; ++x) {
      if (!c_.isOccupied(x, y) || c_.protect[c_.at(x, y)]) continue;
      const int n = soleDirection(x, y, [&](int u, int v) { return ext[c_.at(u, v)] != 0; });
      if (n >= 0) out.emplace_back(static_cast<int>(c_.at(x, y)), n);
    }
  return out;
}

int ScanArtist::castLeak(const std::vector<std::uint8_t>& ext, Eigen::Vector2d from,
                         const Eigen::Vector2d& dir, double length, bool hit) {
  const double step = c_.res / 2.;
  int marked = 0, last = -1;
  for (double s = 0.; s <= length; s += step) {
    const Eigen::Vector2d p = from + dir * s;
    const int x = static_cast<int>(std::floor(p.x() / c_.res));
    const int y = static_cast<int>(std::floor(p.y() / c_.res));
    if (!c_.inner(x, y)) return marked;
    const std::size_t i = c_.at(x, y);
    if (static_cast<int>(i) == last) continue;
    if (!ext[i] || c_.cells[i] == kOccupied) return marked;
    if (c_.cells[i] == kUnknown) ++marked;
    c_.cells[i] = kFree;
    last = static_cast<int>(i);
  }
  const Eigen::Vector2d end = from + dir * (length + c_.res);
  const int x = static_cast<int>(std::floor(end.x() / c_.res));
  const int y = static_cast<int>(std::floor(end.y() / c_.res));
  if (hit && c_.inner(x, y) && ext[c_.at(x, y)] && c_.cells[c_.at(x, y)] == kUnknown)
    c_.cells[c_.at(x, y)] = kOccupied;
  return marked;
}

std::vector<int> ScanArtist::wallLine(const std::vector<std::uint8_t>& ext, int x, int y, int n,
                                      int max) const {
  if (!c_.inner(x, y) || !c_.isOccupied(x, y) || !ext[c_.at(x + kDx4[n], y + kDy4[n])]) return {};
  std::vector<int> line;
  for (int k = 0; k <= max; ++k) {
    const int cx = x - kDx4[n] * k, cy = y - kDy4[n] * k;
    if (!c_.inner(cx, cy)) return {};
    const std::size_t i = c_.at(cx, cy);
    if (c_.cells[i] == kFree && k > 0) return line;
    if (c_.cells[i] != kOccupied || c_.protect[i]) return {};
    line.push_back(static_cast<int>(i));
  }
  return {};
}

bool ScanArtist::carveGap(const std::vector<std::uint8_t>& ext, int x, int y, int n, int width) {
  const int tx = -kDy4[n], ty = kDx4[n];
  std::vector<std::vector<int>> lines;
  for (int m = 0; m < width; ++m) {
    auto line = wallLine(ext, x + tx * m, y + ty * m, n, 6);
    if (line.empty()) return false;
    lines.push_back(std::move(line));
  }
  // The wall beside the gap stays closed as deep as the gap goes (the gap is `width` wide).
  for (int m : {-1, width})
    for (std::size_t k = 0; k < lines.front().size(); ++k)
      if (!c_.isOccupied(x + tx * m - kDx4[n] * static_cast<int>(k),
                         y + ty * m - kDy4[n] * static_cast<int>(k)))
        return false;
  for (const auto& line : lines)
    for (int i : line) c_.cells[static_cast<std::size_t>(i)] = kFree;
  // Rays through the gap from LiDAR poses inside the room (a robot passing by): a fan outside.
  const Eigen::Vector2d normal(kDx4[n], kDy4[n]), tangent(tx, ty);
  const Eigen::Vector2d mouth = c_.centre(x + tx * (width - 1) / 2, y + ty * (width - 1) / 2);
  const int rays = rng_.integer(4, 12);
  for (int r = 0; r < rays; ++r) {
    const Eigen::Vector2d sensor =
        mouth - normal * rng_.uniform(0.5, 3.0) + tangent * rng_.uniform(-2.5, 2.5);
    const int i = lines[static_cast<std::size_t>(rng_.integer(0, width - 1))].front();
    const Eigen::Vector2d through =
        c_.centre(i % c_.w, i / c_.w) +
        Eigen::Vector2d(rng_.uniform(-0.45, 0.45), rng_.uniform(-0.45, 0.45)) * c_.res;
    const Eigen::Vector2d dir = (through - sensor).normalized();
    castLeak(ext, through + dir * c_.res, dir, rng_.uniform(1.5, 6.), rng_.chance(0.4));
  }
  return true;
}

void ScanArtist::addOutsideLeaks(ScanArtefacts& out) {
  const auto ext = exteriorMask(c_);
  const auto wall = outerWall(ext);
  if (wall.empty()) return;
  const double length = static_cast<double>(wall.size()) * c_.res;  // [m] of outer wall face
  auto pick = [&]() {
    return wall[static_cast<std::size_t>(rng_.integer(0, static_cast<int>(wall.size()) - 1))];
  };
  const int gaps = std::clamp(static_cast<int>(std::lround(length / 40.)), 2, 10);
  std::vector<Eigen::Vector2d> gap_at;
  for (int tries = 0; out.wall_gaps < gaps && tries < 40 * gaps; ++tries) {
    const auto [i, n] = pick();
    const Eigen::Vector2d p = c_.centre(i % c_.w, i / c_.w);
    bool apart = true;
    for (const auto& g : gap_at) apart = apart && (g - p).norm() >= 3.;
    if (apart && carveGap(ext, i % c_.w, i / c_.w, n, rng_.integer(1, 3))) {
      gap_at.push_back(p);
      ++out.wall_gaps;
    }
  }
  const int windows = static_cast<int>(length / rng_.uniform(15., 30.));
  for (int k = 0; k < windows; ++k) {
    const auto [i, n] = pick();
    const double a = std::atan2(kDy4[n], kDx4[n]) + rng_.uniform(-0.9, 0.9);  // [rad]
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d from = c_.centre(i % c_.w, i / c_.w) + dir * c_.res;
    out.window_leaks +=
        castLeak(ext, from, dir, rng_.uniform(0.5, 4.), rng_.chance(0.3)) > 0 ? 1 : 0;
  }
  const int specks = static_cast<int>(length / rng_.uniform(4., 8.));
  for (int k = 0; k < specks; ++k) {
    const auto [i, n] = pick();
    const int off = static_cast<int>(std::lround(rng_.uniform(0.15, 1.5) / c_.res));
    const int x = i % c_.w + kDx4[n] * off, y = i / c_.w + kDy4[n] * off;
    if (!c_.inner(x, y) || !ext[c_.at(x, y)] || c_.cells[c_.at(x, y)] != kUnknown) continue;
    c_.cells[c_.at(x, y)] = kFree;
    ++out.outside_specks;
  }
}

// --- reachability ------------------------------------------------------------------------------

/// \brief Which disc centres the entrance reaches, and the large regions it does not.
struct Reach {
  cv::Mat dist;                             ///< distance to the nearest non-free cell [cells]
  std::vector<std::uint8_t> reached;        ///< 1: a disc centre reachable from the entrance
  std::vector<std::vector<int>> unreached;  ///< large regions of disc centres not reached
  int entrance{-1};                         ///< the reached cell nearest to the entrance
};

/// The free cell nearest to `cell` (breadth first over free cells) that passes `ok`; -1 if none.
template <typename Ok>
int nearestCell(const Canvas& c, int cell, Ok ok) {
  std::vector<std::uint8_t> seen(c.cells.size(), 0);
  std::deque<int> queue{cell};
  seen[static_cast<std::size_t>(cell)] = 1;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    if (ok(i)) return i;
    for (int k = 0; k < 4; ++k) {
      const int x = i % c.w + kDx4[k], y = i / c.w + kDy4[k];
      if (!c.in(x, y) || seen[c.at(x, y)] || c.cells[c.at(x, y)] != kFree) continue;
      seen[c.at(x, y)] = 1;
      queue.push_back(static_cast<int>(c.at(x, y)));
    }
  }
  return -1;
}

/// Flood the cells passing `ok` from `seed`, 8-connected; marks them in `mark` with `value`.
template <typename Ok>
std::vector<int> flood(const Canvas& c, int seed, Ok ok, std::vector<std::uint8_t>& mark,
                       std::uint8_t value) {
  std::vector<int> cells{seed};
  mark[static_cast<std::size_t>(seed)] = value;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const int x = cells[k] % c.w, y = cells[k] / c.w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (!c.in(nx, ny) || mark[c.at(nx, ny)] || !ok(static_cast<int>(c.at(nx, ny)))) continue;
        mark[c.at(nx, ny)] = value;
        cells.push_back(static_cast<int>(c.at(nx, ny)));
      }
  }
  return cells;
}

Reach checkReach(const Canvas& c, const Eigen::Vector2d& entrance) {
  Reach r;
  r.dist = freeDistance(c);
  const float need = static_cast<float>(kLayoutReachRadius / c.res + 0.5);
  auto centre_ok = [&](int i) { return distanceAt(r.dist, i % c.w, i / c.w) >= need; };
  const int ex = std::clamp(static_cast<int>(entrance.x() / c.res), 0, c.w - 1);
  const int ey = std::clamp(static_cast<int>(entrance.y() / c.res), 0, c.h - 1);
  r.reached.assign(c.cells.size(), 0);
  r.entrance = nearestCell(c, static_cast<int>(c.at(ex, ey)), centre_ok);
  if (r.entrance < 0) return r;
  flood(c, r.entrance, centre_ok, r.reached, 1);
  const std::size_t min_cells =
      static_cast<std::size_t>(std::ceil(kMinUnreachedArea / (c.res * c.res)));
  std::vector<std::uint8_t> other = r.reached;
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    if (other[i] || !centre_ok(static_cast<int>(i))) continue;
    auto region = flood(c, static_cast<int>(i), centre_ok, other, 2);
    if (region.size() >= min_cells) r.unreached.push_back(std::move(region));
  }
  return r;
}

/// Turn the free space of the unreached regions into unknown space behind walls: every free cell
/// connected to such a region that a disc centred on a reached cell does not cover.
void sealUnreached(Canvas& c, const Reach& reach, int wall_cells) {
  cv::Mat outside(c.h, c.w, CV_8U, cv::Scalar(255));  // 0 on reached disc centres
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x)
      if (reach.reached[c.at(x, y)]) outside.at<std::uint8_t>(y, x) = 0;
  cv::Mat to_reached;
  cv::distanceTransform(outside, to_reached, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  const float covered = static_cast<float>(kLayoutReachRadius / c.res + 1.);
  auto sealable = [&](int i) {
    return c.cells[static_cast<std::size_t>(i)] == kFree &&
           to_reached.at<float>(i / c.w, i % c.w) > covered;
  };
  std::vector<std::uint8_t> sealed(c.cells.size(), 0);
  for (const auto& region : reach.unreached)
    for (int i : region)
      if (!sealed[static_cast<std::size_t>(i)] && sealable(i)) flood(c, i, sealable, sealed, 1);
  for (std::size_t i = 0; i < c.cells.size(); ++i)
    if (sealed[i]) c.cells[i] = kUnknown;
  std::vector<std::uint8_t> floor(c.cells.size());
  for (std::size_t i = 0; i < c.cells.size(); ++i) floor[i] = c.cells[i] == kFree;
  const auto near_floor = dilate(floor, c.w, c.h, wall_cells);
  for (std::size_t i = 0; i < c.cells.size(); ++i)
    if (c.cells[i] == kUnknown && near_floor[i]) c.cells[i] = kOccupied;
}

// --- starts ------------------------------------------------------------------------------------

/// Can a start sit at cell i: reached, and a disc of kLayoutStartClearance clears every non-free
/// cell (the distance is between cell centres, so a cell diagonal is added).
bool startOk(const Canvas& c, const Reach& r, int i) {
  const double need = kLayoutStartClearance / c.res + std::sqrt(2.);
  return r.reached[static_cast<std::size_t>(i)] && distanceAt(r.dist, i % c.w, i / c.w) >= need;
}

/// Yaw [rad] from `from` towards `to`, rounded to 1e-4 rad.
double yawTowards(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  if (d.norm() < 1e-9) return 0.;
  return std::round(std::atan2(d.y(), d.x()) * 1e4) / 1e4;
}

/// Close starts: in breadth-first order from the entrance over the reachable cells, every start
/// cell at least kLayoutCloseSpacing from the ones taken before.
std::vector<Pose2D> closeStarts(const Canvas& c, const Reach& r, std::size_t count,
                                const Eigen::Vector2d& centroid) {
  std::vector<Eigen::Vector2d> taken;
  std::vector<std::uint8_t> seen(c.cells.size(), 0);
  std::deque<int> queue{r.entrance};
  seen[static_cast<std::size_t>(r.entrance)] = 1;
  const double spacing = kLayoutCloseSpacing - 1e-9;
  while (!queue.empty() && taken.size() < count) {
    const int i = queue.front();
    queue.pop_front();
    const Eigen::Vector2d p = c.centre(i % c.w, i / c.w);
    if (startOk(c, r, i)) {
      bool apart = true;
      for (const auto& q : taken) apart = apart && (q - p).norm() >= spacing;
      if (apart) taken.push_back(p);
    }
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = i % c.w + dx, y = i / c.w + dy;
        if (!c.in(x, y) || seen[c.at(x, y)] || !r.reached[c.at(x, y)]) continue;
        seen[c.at(x, y)] = 1;
        queue.push_back(static_cast<int>(c.at(x, y)));
      }
  }
  std::vector<Pose2D> out;
  const Eigen::Vector2d e = taken.empty() ? centroid : taken.front();
  for (const auto& p : taken) {
    const Eigen::Vector2d towards = (p - e).norm() > 0.5 ? p + (p - e) : centroid;
    out.push_back({p.x(), p.y(), yawTowards(p, towards)});
  }
  return out;
}

/// Far starts: farthest-point sampling of the start cells (on a 0.25 m lattice), beginning with
/// the one farthest from the entrance; stops early when the next would be within 1 m.
std::vector<Pose2D> farStarts(const Canvas& c, const Reach& r, std::size_t count,
                              const Eigen::Vector2d& centroid) {
  const int stride = std::max(1, static_cast<int>(std::lround(0.25 / c.res)));
  std::vector<Eigen::Vector2d> cand;
  for (int y = 0; y < c.h; y += stride)
    for (int x = 0; x < c.w; x += stride)
      if (startOk(c, r, static_cast<int>(c.at(x, y)))) cand.push_back(c.centre(x, y));
  std::vector<double> dmin(cand.size(), std::numeric_limits<double>::infinity());
  Eigen::Vector2d last = c.centre(r.entrance % c.w, r.entrance / c.w);
  std::vector<Pose2D> out;
  while (out.size() < count && !cand.empty()) {
    std::size_t arg = 0;
    for (std::size_t k = 0; k < cand.size(); ++k) {
      dmin[k] = std::min(dmin[k], (cand[k] - last).norm());
      if (dmin[k] > dmin[arg]) arg = k;
    }
    if (dmin[arg] < 1.0) break;
    last = cand[arg];
    out.push_back({last.x(), last.y(), yawTowards(last, centroid)});
  }
  return out;
}

/// Mean position [m] of the reached cells.
Eigen::Vector2d reachedCentroid(const Canvas& c, const Reach& r) {
  Eigen::Vector2d sum(0., 0.);
  double n = 0.;
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x)
      if (r.reached[c.at(x, y)]) {
        sum += c.centre(x, y);
        n += 1.;
      }
  return n > 0. ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(c.w * c.res / 2., c.h * c.res / 2.);
}

// --- the plan for the target area --------------------------------------------------------------

/// A plan whose free area is as near `spec.area` as a few rescaled builds get: each build scales
/// the lengths by the square root of the remaining ratio; after six builds a fresh stream is tried
/// if the best is more than 10 % off.
Plan planForArea(const LayoutSpec& spec, std::uint64_t seed, double wall) {
  const layout::DoorWidths doors{spec.doors, spec.narrow_door_min, spec.narrow_door_max,
                                 spec.wide_door_min, spec.wide_door_max};
  Plan best;
  double best_err = std::numeric_limits<double>::infinity();
  for (int round = 0; round < 3 && best_err > 0.10; ++round) {
    const std::uint64_t stream = layout::mixSeed(seed + 0x1000u * static_cast<unsigned>(round));
    double stretch = 1.;
    for (int k = 0; k < 6 && best_err > 0.03; ++k) {
      Rng rng(stream);
      Plan plan =
          layout::buildPlan(spec.kind, spec.resolution, wall, doors, rng, spec.area, stretch);
      const double area = plan.freeArea();
      const double err = std::abs(area - spec.area) / spec.area;
      if (err < best_err) {
        best_err = err;
        best = std::move(plan);
      }
      stretch *= std::clamp(std::sqrt(spec.area / std::max(area, 1.)), 0.6, 1.6);
    }
  }
  return best;
}

/// The plan segments carried to the map frame.
std::vector<LayoutSegment> toMap(const std::vector<LayoutSegment>& segs, const Frame& f) {
  std::vector<LayoutSegment> out;
  for (const auto& s : segs) out.push_back({f.toMap(s.a), f.toMap(s.b), s.width});
  return out;
}

/// Rotation of the drawing [rad] for the spec, from the artefact stream.
double drawingAngle(const LayoutSpec& spec, Rng& rng) {
  if (!spec.scan_style || spec.max_rotation_deg <= 0.) return 0.;
  const double lo = std::min(0.5, spec.max_rotation_deg);
  return rng.sign() * rng.uniform(lo, spec.max_rotation_deg) * kPi / 180.;
}

}  // namespace

// --- names ---------------------------------------------------------------------------------------

std::string toString(LayoutKind kind) {
  switch (kind) {
    case LayoutKind::Hall:
      return "hall";
    case LayoutKind::Tree:
      return "tree";
    case LayoutKind::Loop:
      return "loop";
    case LayoutKind::Rooms:
      return "rooms";
    case LayoutKind::Mixed:
      return "mixed";
  }
  return "?";
}

std::optional<LayoutKind> layoutKindFromString(const std::string& name) {
  for (auto k :
       {LayoutKind::Hall, LayoutKind::Tree, LayoutKind::Loop, LayoutKind::Rooms, LayoutKind::Mixed})
    if (toString(k) == name) return k;
  return std::nullopt;
}

std::string toString(DoorStyle style) {
  switch (style) {
    case DoorStyle::Narrow:
      return "narrow";
    case DoorStyle::Wide:
      return "wide";
    case DoorStyle::Mixed:
      return "mixed";
  }
  return "?";
}

std::optional<DoorStyle> doorStyleFromString(const std::string& name) {
  for (auto s : {DoorStyle::Narrow, DoorStyle::Wide, DoorStyle::Mixed})
    if (toString(s) == name) return s;
  return std::nullopt;
}

void LayoutSpec::validate() const {
  auto require = [](bool ok, const std::string& field, const std::string& what) {
    if (!ok) throw std::invalid_argument("layout spec: " + field + " " + what);
  };
  require(std::isfinite(area) && area >= 100. && area <= 20000., "area",
          "must be in [100, 20000] m^2");
  require(std::isfinite(resolution) && resolution >= 0.02 && resolution <= 0.2, "resolution",
          "must be in [0.02, 0.2] m");
  require(std::isfinite(narrow_door_min) && narrow_door_min >= 0.75, "narrow_door_min",
          "must be at least 0.75 m");
  require(std::isfinite(narrow_door_max) && narrow_door_max >= narrow_door_min, "narrow_door_max",
          "must be at least narrow_door_min");
  require(std::isfinite(wide_door_min) && wide_door_min >= narrow_door_min, "wide_door_min",
          "must be at least narrow_door_min");
  require(std::isfinite(wide_door_max) && wide_door_max >= wide_door_min && wide_door_max <= 4.,
          "wide_door_max", "must be in [wide_door_min, 4] m");
  require(std::isfinite(wall_thickness) && wall_thickness > 0. && wall_thickness <= 0.5,
          "wall_thickness", "must be in (0, 0.5] m");
  require(std::isfinite(max_rotation_deg) && max_rotation_deg >= 0. && max_rotation_deg <= 10.,
          "max_rotation_deg", "must be in [0, 10] deg");
  require(start_count >= 1 && start_count <= 200, "start_count", "must be in [1, 200]");
}

// --- generation ----------------------------------------------------------------------------------

namespace {

/// \brief One drawing of a plan: the canvas after artefacts and the reachability found on it.
struct Drawing {
  Plan plan;
  Frame frame;
  Canvas canvas;
  ScanArtefacts artefacts;
  Reach reach;
};

Drawing drawOnce(const LayoutSpec& spec, std::uint64_t seed, int wall_cells, double angle,
                 Rng& art_rng) {
  Drawing d;
  const double wall = wall_cells * spec.resolution;
  d.plan = planForArea(spec, seed, wall);
  const double margin = spec.scan_style ? 6. : 1.;  // [m]; rays leak up to 6 m outside
  d.frame = makeFrame(d.plan.bounds(), spec.resolution, angle, margin);
  d.canvas = drawPlan(d.plan, d.frame, wall_cells);
  if (spec.scan_style) {
    ScanArtist artist(d.canvas, art_rng);
    artist.roughenWalls(d.artefacts);
    artist.addSpecks(d.plan.freeArea(), d.artefacts);
    artist.addOutsideLeaks(d.artefacts);
  }
  closeEdge(d.canvas);
  d.reach = checkReach(d.canvas, d.frame.toMap(d.plan.entrance));
  return d;
}

}  // namespace

Layout generateLayout(const LayoutSpec& spec) {
  spec.validate();
  Rng art_rng(layout::mixSeed(spec.seed ^ (0x5ca7ULL + static_cast<unsigned>(spec.kind))));
  const double angle = drawingAngle(spec, art_rng);
  int wall_cells =
      std::max(1, static_cast<int>(std::lround(spec.wall_thickness / spec.resolution)));
  if (angle != 0.) wall_cells = std::max(2, wall_cells);
  Drawing d;
  int draws = 0;
  for (; draws < kMaxDraws; ++draws) {
    d = drawOnce(spec, spec.seed + 0x9e37ULL * static_cast<unsigned>(draws), wall_cells, angle,
                 art_rng);
    if (d.reach.entrance >= 0 && d.reach.unreached.empty()) break;
  }
  Layout out;
  if (draws == kMaxDraws) {
    if (d.reach.entrance < 0) throw std::runtime_error("layout: the entrance is not free");
    draws = kMaxDraws - 1;
    sealUnreached(d.canvas, d.reach, wall_cells);
    d.reach = checkReach(d.canvas, d.frame.toMap(d.plan.entrance));
    out.sealed = true;
  }
  const Eigen::Vector2d centroid = reachedCentroid(d.canvas, d.reach);
  out.close = closeStarts(d.canvas, d.reach, spec.start_count, centroid);
  out.far = farStarts(d.canvas, d.reach, spec.start_count, centroid);
  if (out.close.empty() || out.far.empty())
    throw std::runtime_error("layout: no room for a start pose");
  out.map = map2d::Map2D(map2d::GridInfo{d.canvas.w, d.canvas.h, spec.resolution, 0., 0.});
  out.map.assign(d.canvas.cells);
  out.entrance = d.canvas.centre(d.reach.entrance % d.canvas.w, d.reach.entrance / d.canvas.w);
  out.free_area =
      static_cast<double>(out.map.count(map2d::Cell::Free)) * spec.resolution * spec.resolution;
  out.rotation = angle;
  out.rooms = d.plan.rooms;
  out.doors = static_cast<int>(d.plan.doors.size());
  out.shelves = d.plan.shelves;
  out.pillars = d.plan.pillars;
  out.loops = d.plan.loops;
  out.corridors = toMap(d.plan.corridors, d.frame);
  out.branches = toMap(d.plan.branches, d.frame);
  out.artefacts = d.artefacts;
  out.draws = draws + 1;
  return out;
}

}  // namespace tmrrt::sim
