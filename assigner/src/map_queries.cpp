#include "tmrrt/assigner/map_queries.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "disc_memo.h"

namespace tmrrt::assigner {

namespace {

/// Call f(cell state, cell centre) for every cell whose centre is within `radius` of p; stops when
/// f returns true. Returns whether it stopped early. The reference form of the disc: the row spans
/// below select exactly these cells; it serves points that are not finite.
template <typename F>
bool forEachCellInDisc(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius, F&& f) {
  const double res = map.resolution();
  const map2d::CellIndex c = map.worldToCellUnchecked(p.x(), p.y());
  const int n = static_cast<int>(std::ceil(radius / res)) + 1;
  const double r2 = radius * radius;
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const Eigen::Vector2d w = map.cellToWorld(c.x + dx, c.y + dy);
      if ((w - p).squaredNorm() > r2) continue;
      if (f(map.get(c.x + dx, c.y + dy), w)) return true;
    }
  }
  return false;
}

/// The cells of one row of a disc: columns [x0, x1] (empty when x0 > x1).
struct Span {
  int x0{0};
  int x1{-1};
  bool empty() const { return x0 > x1; }
};

/// Decides membership of the cells of one row in a disc with the reference test, (centre - p)^2
/// <= r^2 computed as cellToWorld and Eigen's squaredNorm compute it, so that the spans hold the
/// same cells as forEachCellInDisc. Along a row the centre's x offset grows monotonically, so the
/// cells that pass form one contiguous span.
class RowTest {
 public:
  RowTest(const map2d::Map2D& map, const Eigen::Vector2d& p, double r2, int row)
      : ox_(map.info().origin_x), res_(map.resolution()), px_(p.x()), r2_(r2) {
    const double dy = map.cellToWorld(0, row).y() - p.y();
    ey_ = dy * dy;
  }
  bool inside(int x) const {
    const double dx = ox_ + (x + 0.5) * res_ - px_;  // Map2D::cellToWorld(x, .).x() - p.x()
    return !(dx * dx + ey_ > r2_);
  }
  /// The span of the row within columns [lo, hi]; `mid` is the column whose centre is nearest p.
  Span span(int lo, int hi, int mid) const {
    if (mid < lo || mid > hi || !inside(mid)) return {};
    const double left = r2_ - ey_;
    const int half =
        left > 0. ? static_cast<int>(std::min(std::sqrt(left) / res_, 1e9)) : 0;  // [cells]
    Span s{std::clamp(mid - half, lo, mid), std::clamp(mid + half, mid, hi)};
    if (inside(s.x0)) {
      while (s.x0 > lo && inside(s.x0 - 1)) --s.x0;
    } else {
      while (!inside(s.x0)) ++s.x0;  // stops at mid at the latest
    }
    if (inside(s.x1)) {
      while (s.x1 < hi && inside(s.x1 + 1)) ++s.x1;
    } else {
      while (!inside(s.x1)) --s.x1;
    }
    return s;
  }

 private:
  double ox_, res_, px_, r2_, ey_{0.};
};

/// The column whose centre is nearest to x = px [m] among c - 1, c, c + 1 (c: the cell holding p).
int nearestColumn(const map2d::Map2D& map, double px, int c) {
  int best = c;
  double best_d = std::abs(map.cellToWorld(c, 0).x() - px);
  for (int x : {c - 1, c + 1}) {
    const double d = std::abs(map.cellToWorld(x, 0).x() - px);
    if (d < best_d) best = x, best_d = d;
  }
  return best;
}

/// Call f(row, span) for every row of the disc of `radius` around p with a non-empty span; stops
/// when f returns true. Returns whether it stopped early. Same cells as forEachCellInDisc; p must
/// be finite.
template <typename F>
bool forEachSpanInDisc(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius, F&& f) {
  const double res = map.resolution();
  const map2d::CellIndex c = map.worldToCellUnchecked(p.x(), p.y());
  const int n = static_cast<int>(std::ceil(radius / res)) + 1;
  const double r2 = radius * radius;
  const int mid = nearestColumn(map, p.x(), c.x);
  for (int y = c.y - n; y <= c.y + n; ++y) {
    const Span s = RowTest(map, p, r2, y).span(c.x - n, c.x + n, mid);
    if (!s.empty() && f(y, s)) return true;
  }
  return false;
}

/// Number of cells of row y, columns [x0, x1], in `state` (cells outside the map are unknown).
int countInRow(const map2d::Map2D& map, int y, Span s, map2d::Cell state) {
  const int len = s.x1 - s.x0 + 1;
  if (y < 0 || y >= map.height()) return state == map2d::Cell::Unknown ? len : 0;
  const int a = std::max(s.x0, 0), b = std::min(s.x1, map.width() - 1);
  const int outside = a > b ? len : len - (b - a + 1);
  int count = state == map2d::Cell::Unknown ? outside : 0;
  if (a > b) return count;
  const std::int8_t* row = map.raster().data() + static_cast<std::size_t>(y) * map.width();
  const auto v = static_cast<std::int8_t>(state);
  for (int x = a; x <= b; ++x) count += row[x] == v;
  return count;
}

bool anyInRow(const map2d::Map2D& map, int y, Span s, map2d::Cell state) {
  if (y < 0 || y >= map.height()) return state == map2d::Cell::Unknown;
  const int a = std::max(s.x0, 0), b = std::min(s.x1, map.width() - 1);
  if (state == map2d::Cell::Unknown && (a > b || a > s.x0 || b < s.x1)) return true;
  const std::int8_t* row = map.raster().data() + static_cast<std::size_t>(y) * map.width();
  const auto v = static_cast<std::int8_t>(state);
  for (int x = a; x <= b; ++x)
    if (row[x] == v) return true;
  return false;
}

/// The cells forEachSpanInDisc (and cellAt) may read for the disc of `radius` around p.
DiscMemo::Cells discCells(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius) {
  const map2d::CellIndex c = map.worldToCellUnchecked(p.x(), p.y());
  const int n = static_cast<int>(std::ceil(radius / map.resolution())) + 1;  // [cells]
  return {c.x - n, c.y - n, c.x + n, c.y + n};
}

enum class Query { Count = 1, Any = 2 };

int queryKind(Query q, map2d::Cell state) {
  return static_cast<int>(q) * 256 + static_cast<std::uint8_t>(static_cast<std::int8_t>(state));
}

/// This thread's memo of answers (the explore tool runs episodes on several threads).
DiscMemo& memo() {
  thread_local DiscMemo m;
  return m;
}

}  // namespace

int countCells(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius,
               map2d::Cell state) {
  int count = 0;
  if (!p.allFinite() || !std::isfinite(radius)) {
    forEachCellInDisc(map, p, radius, [&](map2d::Cell s, const Eigen::Vector2d&) {
      count += s == state ? 1 : 0;
      return false;
    });
    return count;
  }
  const DiscMemo::Cells cells = discCells(map, p, radius);
  const int kind = queryKind(Query::Count, state);
  if (const std::optional<int> known = memo().find(map, p, radius, kind, cells)) return *known;
  forEachSpanInDisc(map, p, radius, [&](int y, Span s) {
    count += countInRow(map, y, s, state);
    return false;
  });
  memo().store(map, p, radius, kind, cells, count);
  return count;
}

double informationGain(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius) {
  const double res = map.resolution();
  return countCells(map, p, radius, map2d::Cell::Unknown) * res * res;
}

double sharedUnknownArea(const map2d::Map2D& map, const Eigen::Vector2d& p,
                         const Eigen::Vector2d& q, double radius) {
  if ((p - q).norm() > 2. * radius + map.resolution()) return 0.;
  const double r2 = radius * radius;
  int count = 0;
  if (!p.allFinite() || !q.allFinite()) {
    forEachCellInDisc(map, p, radius, [&](map2d::Cell s, const Eigen::Vector2d& w) {
      if (s == map2d::Cell::Unknown && (w - q).squaredNorm() <= r2) ++count;
      return false;
    });
  } else {
    const map2d::CellIndex cq = map.worldToCellUnchecked(q.x(), q.y());
    const int mid_q = nearestColumn(map, q.x(), cq.x);
    forEachSpanInDisc(map, p, radius, [&](int y, Span s) {
      // The cells of the row within both discs: q's span clipped to p's (one interval again).
      const RowTest in_q(map, q, r2, y);
      // q's nearest column clamped to p's span lies in the overlap whenever there is one.
      const Span both = in_q.span(s.x0, s.x1, std::clamp(mid_q, s.x0, s.x1));
      if (!both.empty()) count += countInRow(map, y, both, map2d::Cell::Unknown);
      return false;
    });
  }
  const double res = map.resolution();
  return count * res * res;
}

bool anyCellWithin(const map2d::Map2D& map, const Eigen::Vector2d& p, double radius,
                   map2d::Cell state) {
  if (cellAt(map, p) == state) return true;
  if (!p.allFinite() || !std::isfinite(radius))
    return forEachCellInDisc(map, p, radius,
                             [&](map2d::Cell s, const Eigen::Vector2d&) { return s == state; });
  const DiscMemo::Cells cells = discCells(map, p, radius);
  const int kind = queryKind(Query::Any, state);
  if (const std::optional<int> known = memo().find(map, p, radius, kind, cells)) return *known != 0;
  const bool any =
      forEachSpanInDisc(map, p, radius, [&](int y, Span s) { return anyInRow(map, y, s, state); });
  memo().store(map, p, radius, kind, cells, any ? 1 : 0);
  return any;
}

map2d::Cell cellAt(const map2d::Map2D& map, const Eigen::Vector2d& p) {
  return map.get(map.worldToCellUnchecked(p.x(), p.y()));
}

}  // namespace tmrrt::assigner
