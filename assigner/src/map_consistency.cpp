#include "tmrrt/assigner/map_consistency.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace tmrrt::assigner {
namespace {

using map2d::Cell;

/// Is there an occupied cell of `m` within `r` cells of (x, y) (Chebyshev distance)?
bool occupiedNear(const map2d::Map2D& m, int x, int y, int r) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (m.get(x + dx, y + dy) == Cell::Occupied) return true;
  return false;
}

/// Counts cell (x, y) of `after`, which is (x + d.before_dx, y + d.before_dy) of `before`.
void count(const map2d::Map2D& before, const map2d::Map2D& after, int x, int y, int margin,
           bool keep, MapDiff& d) {
  const int xb = x + d.before_dx, yb = y + d.before_dy;
  ++d.compared;
  const Cell b = before.cellUnchecked(xb, yb), a = after.cellUnchecked(x, y);
  if (b == a) return;
  if (b == Cell::Free && a == Cell::Occupied) {
    ++d.free_to_occupied;
    if (keep) d.free_to_occupied_cells.push_back({x, y});
    // A wall where the robot had seen open floor, not next to a wall it had seen (a wall that
    // moved by a cell or two under localisation drift is).
    if (!occupiedNear(before, xb, yb, margin)) ++d.contradictions;
  } else if (b == Cell::Occupied && a == Cell::Free) {
    ++d.occupied_to_free;
    if (keep) d.occupied_to_free_cells.push_back({x, y});
    // A wall erased, not moved: no wall of the new map next to it.
    if (!occupiedNear(after, x, y, margin)) ++d.contradictions;
  } else if (b == Cell::Unknown) {
    ++d.newly_known;
  }
}

bool sameGeometry(const map2d::GridInfo& a, const map2d::GridInfo& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin_x == b.origin_x && a.origin_y == b.origin_y;
}

/// "An occupied cell within one cell" of a map, over a rectangle of `after`'s cells.
class NearWalls {
 public:
  NearWalls(const map2d::Map2D& m, int dx, int dy, int x0, int y0, int x1, int y1)
      : x0_(x0), y0_(y0), w_(x1 - x0), h_(y1 - y0) {
    // Occupied cells one cell beyond the rectangle, then a 3 x 3 max (rows, then columns).
    const int W = w_ + 2, H = h_ + 2;
    std::vector<std::uint8_t> occ(static_cast<std::size_t>(W) * H), rows(occ.size());
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        occ[static_cast<std::size_t>(y) * W + x] =
            m.get(x0 - 1 + x + dx, y0 - 1 + y + dy) == Cell::Occupied;
    for (int y = 0; y < H; ++y)
      for (int x = 1; x + 1 < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        rows[i] = occ[i - 1] | occ[i] | occ[i + 1];
      }
    near_.assign(static_cast<std::size_t>(w_) * h_, 0);
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const std::size_t i = static_cast<std::size_t>(y + 1) * W + x + 1;
        near_[static_cast<std::size_t>(y) * w_ + x] = rows[i - W] | rows[i] | rows[i + W];
      }
  }
  bool at(int x, int y) const {
    x -= x0_;
    y -= y0_;
    return x >= 0 && y >= 0 && x < w_ && y < h_ && near_[static_cast<std::size_t>(y) * w_ + x];
  }

 private:
  int x0_, y0_, w_, h_;
  std::vector<std::uint8_t> near_;
};

/// Every `stride`-th cell of `cells` (all of them for stride 1).
std::vector<Eigen::Vector2d> sample(const std::vector<map2d::CellIndex>& cells,
                                    std::size_t stride) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < cells.size(); i += stride) out.emplace_back(cells[i].x, cells[i].y);
  return out;
}

}  // namespace

MapDiff compareMaps(const map2d::Map2D& before, const map2d::Map2D& after, int margin,
                    bool keep_cells) {
  if (margin < 0) throw std::invalid_argument("compareMaps: margin must be >= 0 cells");
  MapDiff d;
  if (before.empty() || after.empty()) return d;
  if (sameGeometry(before.info(), after.info())) {
    // Equal stamps mean equal cells: read only the tiles written since the maps parted.
    const auto& sb = before.tileStamps();
    const auto& sa = after.tileStamps();
    const int w = after.width(), h = after.height(), k = map2d::Map2D::kTileSize;
    for (int ty = 0; ty < after.tilesY(); ++ty)
      for (int tx = 0; tx < after.tilesX(); ++tx) {
        const auto t = static_cast<std::size_t>(ty) * after.tilesX() + tx;
        if (sa[t] == sb[t]) continue;
        for (int y = ty * k; y < std::min(h, (ty + 1) * k); ++y)
          for (int x = tx * k; x < std::min(w, (tx + 1) * k); ++x)
            count(before, after, x, y, margin, keep_cells, d);
      }
    return d;
  }
  const double res = after.resolution();
  if (std::abs(before.resolution() - res) > 1e-9 * res) {
    d.comparable = false;
    return d;
  }
  const double fx = (after.info().origin_x - before.info().origin_x) / res;
  const double fy = (after.info().origin_y - before.info().origin_y) / res;
  const double rx = std::round(fx), ry = std::round(fy);
  if (std::abs(fx - rx) > 1e-3 || std::abs(fy - ry) > 1e-3 || std::abs(rx) > 1e7 ||
      std::abs(ry) > 1e7) {
    d.comparable = false;
    return d;
  }
  d.before_dx = static_cast<int>(rx);
  d.before_dy = static_cast<int>(ry);
  const int x0 = std::max(0, -d.before_dx),
            x1 = std::min(after.width(), before.width() - d.before_dx);
  const int y0 = std::max(0, -d.before_dy),
            y1 = std::min(after.height(), before.height() - d.before_dy);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) count(before, after, x, y, margin, keep_cells, d);
  return d;
}

Alignment alignFlips(const map2d::Map2D& before, const map2d::Map2D& after, const MapDiff& diff,
                     const Eigen::Vector2d& pivot, const AlignmentParams& p) {
  if (!pivot.allFinite()) throw std::invalid_argument("alignFlips: the pivot must be finite");
  if (!(p.max_yaw >= 0.) || !(p.yaw_step > 0.) || !(p.max_shift >= 0.) || p.max_cells < 1 ||
      !std::isfinite(p.max_yaw) || !std::isfinite(p.yaw_step) || !std::isfinite(p.max_shift) ||
      !(p.enough >= 0. && p.enough <= 1.))
    throw std::invalid_argument("alignFlips: bad parameters");
  Alignment best;
  const std::size_t n = diff.free_to_occupied_cells.size() + diff.occupied_to_free_cells.size();
  if (n == 0 || after.empty()) return best;
  const std::size_t stride = (n + p.max_cells - 1) / p.max_cells;
  const std::vector<Eigen::Vector2d> f2o = sample(diff.free_to_occupied_cells, stride);
  const std::vector<Eigen::Vector2d> o2f = sample(diff.occupied_to_free_cells, stride);
  best.cells = f2o.size() + o2f.size();

  // Everything in `after`'s cells (cell centres at integers).
  const double res = after.resolution();
  const Eigen::Vector2d c((pivot.x() - after.info().origin_x) / res - 0.5,
                          (pivot.y() - after.info().origin_y) / res - 0.5);
  const int shift = static_cast<int>(std::floor(p.max_shift / res + 1e-9));
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300, far = 0.;
  for (const auto* cells : {&f2o, &o2f})
    for (const Eigen::Vector2d& q : *cells) {
      lo_x = std::min(lo_x, q.x()), hi_x = std::max(hi_x, q.x());
      lo_y = std::min(lo_y, q.y()), hi_y = std::max(hi_y, q.y());
      far = std::max(far, (q - c).norm());
    }
  // Where a tried motion can take a flipped cell (the pivot may be far from the flips).
  const double reach = shift + far * 2. * std::sin(std::min(p.max_yaw, M_PI) / 2.) + 2.;
  const int x0 = static_cast<int>(std::floor(lo_x - reach)),
            x1 = static_cast<int>(std::ceil(hi_x + reach)) + 1;
  const int y0 = static_cast<int>(std::floor(lo_y - reach)),
            y1 = static_cast<int>(std::ceil(hi_y + reach)) + 1;
  const NearWalls old_walls(before, diff.before_dx, diff.before_dy, x0, y0, x1, y1);
  const NearWalls new_walls(after, 0, 0, x0, y0, x1, y1);

  const int steps = static_cast<int>(std::floor(p.max_yaw / p.yaw_step + 1e-9));
  const std::size_t enough = static_cast<std::size_t>(std::ceil(p.enough * best.cells));
  // Shifts [cells] from the smallest outwards.
  std::vector<std::pair<int, int>> shifts;
  for (int dy = -shift; dy <= shift; ++dy)
    for (int dx = -shift; dx <= shift; ++dx) shifts.emplace_back(dx, dy);
  std::stable_sort(shifts.begin(), shifts.end(), [](const auto& a, const auto& b) {
    return a.first * a.first + a.second * a.second < b.first * b.first + b.second * b.second;
  });
  std::vector<Eigen::Vector2d> back(f2o.size()), ahead(o2f.size());
  best.explained = 0;
  bool first = true;
  for (int k = 0; k <= 2 * steps; ++k) {
    // 0, +step, -step, +2 step, ...
    const int s = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);
    const double yaw = s * p.yaw_step;
    const double cs = std::cos(yaw), sn = std::sin(yaw);
    // Rotated about the pivot; shifts are added per motion below.
    for (std::size_t i = 0; i < f2o.size(); ++i) {  // R^-1 (q - c) + c
      const Eigen::Vector2d d = f2o[i] - c;
      back[i] = Eigen::Vector2d(cs * d.x() + sn * d.y(), -sn * d.x() + cs * d.y()) + c;
    }
    for (std::size_t i = 0; i < o2f.size(); ++i) {  // R (q - c) + c
      const Eigen::Vector2d d = o2f[i] - c;
      ahead[i] = Eigen::Vector2d(cs * d.x() - sn * d.y(), sn * d.x() + cs * d.y()) + c;
    }
    for (const auto& [dx, dy] : shifts) {
      // new = R (old - c) + c + t: a new wall at q came from R^-1 (q - t - c) + c, which is
      // back[i] minus R^-1 t; an old wall at q went to ahead[i] + t.
      const double tx = cs * dx + sn * dy, ty = -sn * dx + cs * dy;
      std::size_t e = 0;
      for (const Eigen::Vector2d& q : back)
        e += old_walls.at(static_cast<int>(std::lround(q.x() - tx)),
                          static_cast<int>(std::lround(q.y() - ty)));
      for (const Eigen::Vector2d& q : ahead)
        e += new_walls.at(static_cast<int>(std::lround(q.x() + dx)),
                          static_cast<int>(std::lround(q.y() + dy)));
      if (first) best.identity = e;  // the identity is tried first
      if (first || e > best.explained) {
        first = false;
        best.explained = e;
        best.yaw = yaw;
        best.shift = Eigen::Vector2d(dx * res, dy * res);
        if (best.explained >= enough) return best;
      }
    }
  }
  return best;
}

}  // namespace tmrrt::assigner
