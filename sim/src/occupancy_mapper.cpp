#include "tmrrt/sim/occupancy_mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tmrrt/sim/grid_ray.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tmrrt::sim {

using map2d::Cell;

namespace {
/// The return is taken this far [cells] beyond the measured range when choosing the hit cell: an
/// exact range ends on the obstacle cell's boundary, and without a tolerance the last bit of
/// rounding (a start yaw of 1.5708 instead of pi/2 is 4e-6 rad, 3e-4 cells at 3.5 m) would put the
/// hit in the free cell before the wall and mark it occupied. 0.1 cell = 5 mm at 0.05 m.
constexpr double kHitDepth = 0.1;
}  // namespace

OccupancyMapper::OccupancyMapper(const map2d::GridInfo& info, const MappingParams& params)
    : info_(info), params_(params) {
  info_.validate("robot map");
  const auto n = static_cast<std::size_t>(info_.width) * info_.height;
  logodds_.assign(n, 0.f);
  state_.assign(n, static_cast<std::int8_t>(Cell::Unknown));
  stamp_.assign(n, 0);
  const bool clamped = 0.f <= static_cast<float>(params_.logodds_min);
  clamped_.assign((n + 63) / 64, clamped ? ~0ull : 0ull);
  constexpr int kB = 1 << kBlockBits;
  bw_ = (info_.width + kB - 1) / kB;
  open_.assign(static_cast<std::size_t>(bw_) * ((info_.height + kB - 1) / kB), 0);
  if (!clamped)
    for (int y = 0; y < info_.height; ++y)
      for (int x = 0; x < info_.width; ++x)
        ++open_[static_cast<std::size_t>(y >> kBlockBits) * bw_ + (x >> kBlockBits)];
}

void OccupancyMapper::update(int index, float delta, std::vector<CellChange>& changes) {
  const auto i = static_cast<std::size_t>(index);
  float& l = logodds_[i];
  const auto lmin = static_cast<float>(params_.logodds_min);
  l = std::clamp(l + delta, lmin, static_cast<float>(params_.logodds_max));
  const std::uint64_t bit = 1ull << (i & 63);
  const bool was = (clamped_[i >> 6] & bit) != 0, is = l <= lmin;
  if (was != is) {
    clamped_[i >> 6] ^= bit;
    auto& o = open_[static_cast<std::size_t>((index / info_.width) >> kBlockBits) * bw_ +
                    ((index % info_.width) >> kBlockBits)];
    o = static_cast<std::uint8_t>(is ? o - 1 : o + 1);
  }
  const Cell s = l > params_.occupied_threshold
                     ? Cell::Occupied
                     : (l < params_.free_threshold ? Cell::Free : Cell::Unknown);
  const auto before = static_cast<Cell>(state_[i]);
  if (s != before) {
    state_[i] = static_cast<std::int8_t>(s);
    changes.push_back({index, before, s});
  }
}

void OccupancyMapper::integrate(const Pose2D& pose, const Scan& scan,
                                std::vector<CellChange>& changes) {
  ++scan_id_;
  const double res = info_.resolution;
  const double ox = (pose.x - info_.origin_x) / res, oy = (pose.y - info_.origin_y) / res;
  const int w = info_.width, h = info_.height;
  const std::uint32_t hit_mark = 2 * scan_id_ + 1;  // odd: hit this scan; even: updated as free
  const std::uint32_t free_mark = 2 * scan_id_;
  hits_.clear();
  const std::size_t n = scan.ranges.size();
  if (cos_.size() != n ||
      (n > 1 && std::abs(std::atan2(sin_[1], cos_[1]) - scan.angle_increment) > 1e-12)) {
    cos_.resize(n);
    sin_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cos_[i] = std::cos(static_cast<double>(i) * scan.angle_increment);
      sin_[i] = std::sin(static_cast<double>(i) * scan.angle_increment);
    }
  }
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  // Beam directions in the map frame, for both passes.
  ca_.resize(n);
  sa_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    ca_[i] = cy * cos_[i] - sy * sin_[i];
    sa_[i] = sy * cos_[i] + cy * sin_[i];
  }
  // Pass 1: hit cells (stop_: the beam's hit cell, -1 none, -2 off the grid).
  stop_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    // A beam ending on another robot (kHitRobot) marks no hit with filter_robots: the space up to
    // the robot is free, the robot itself is not a wall of the map.
    if (!scan.hit[i] || (scan.hit[i] == kHitRobot && params_.filter_robots)) continue;
    const double ca = ca_[i], sa = sa_[i];
    const double r =
        scan.ranges[i] / res + kHitDepth;  // past the cell boundary: inside the hit cell
    const int ix = floorToInt(ox + r * ca);
    const int iy = floorToInt(oy + r * sa);
    if (ix < 0 || iy < 0 || ix >= w || iy >= h) {
      stop_[i] = -2;
      continue;
    }
    const int idx = iy * w + ix;
    stop_[i] = idx;
    if (stamp_[static_cast<std::size_t>(idx)] != hit_mark) {
      stamp_[static_cast<std::size_t>(idx)] = hit_mark;
      hits_.push_back(idx);
    }
  }
  // Pass 2: free cells along each beam, before its end: the cells the beam crosses (Amanatides-Woo,
  // as traverseGrid). A cell at the free clamp is skipped (a miss cannot change it; whether another
  // beam of this scan hits it does not matter either, since the hits are applied after this pass);
  // any other cell is updated once per scan and never when a beam of this scan ends in it.
  const auto miss = static_cast<float>(params_.logodds_miss);
  std::uint32_t* const stamp = stamp_.data();
  const std::uint64_t* const clamped = clamped_.data();
  const int ix0 = floorToInt(ox), iy0 = floorToInt(oy);
  const bool origin_in = ix0 >= 0 && iy0 >= 0 && ix0 < w && iy0 < h;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto visit = [&](int idx) {
    const auto u = static_cast<std::uint32_t>(idx);
    if (!((clamped[u >> 6] >> (u & 63)) & 1) &&
        stamp[idx] < free_mark) {  // neither hit nor updated in this scan
      stamp[idx] = free_mark;
      update(idx, miss, changes);
    }
  };
  constexpr int kB = 1 << kBlockBits;
  const std::uint8_t* const open = open_.data();
  const int bw = bw_;
  // Beams whose cells all lie on the grid are traversed on row-major indices without bounds checks
  // (the cells crossed lie in the box of the end cells, give or take a tie: 1-cell slack), several
  // at a time so that their stepping (a branch-free select per cell) overlaps.
  if (fast_.size() < n) fast_.resize(n);
  std::size_t nfast = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double len = scan.ranges[i] / res;
    const double ca = ca_[i], sa = sa_[i];
    const int stop = stop_[i];  // the hit cell of this beam, never marked free
    const int fx = floorToInt(ox + len * ca), fy = floorToInt(oy + len * sa);
    if (!origin_in || fx < 1 || fy < 1 || fx >= w - 1 || fy >= h - 1 || stop == -2) {
      // Slow path near the grid's edge.
      const int ex = stop >= 0 ? stop % w : -1, ey = stop >= 0 ? stop / w : -1;
      traverseGrid(ox, oy, ca, sa, len, [&](int ix, int iy, double) {
        if (ix < 0 || iy < 0 || ix >= w || iy >= h) return false;
        if (ix == ex && iy == ey) return false;
        visit(iy * w + ix);
        return true;
      });
      continue;
    }
    // Walk the 8 x 8 blocks along the beam while they are all at the free clamp (nothing to do
    // there; the hit cell's block counts as work): the cell traversal starts half a cell before
    // the first block with work, or not at all when the beam ends first.
    const int sbx = ca > 0 ? 1 : -1, sby = sa > 0 ? 1 : -1;
    int bx = ix0 >> kBlockBits, by = iy0 >> kBlockBits;
    const int stop_block =
        stop >= 0 ? ((stop / w) >> kBlockBits) * bw + ((stop % w) >> kBlockBits) : -1;
    const double tdx = ca != 0. ? std::abs(1. / ca) : kInf,
                 tdy = sa != 0. ? std::abs(1. / sa) : kInf;
    double tbx = ca != 0. ? (ca > 0 ? ((bx + 1) * kB - ox) : (ox - bx * kB)) * tdx : kInf;
    double tby = sa != 0. ? (sa > 0 ? ((by + 1) * kB - oy) : (oy - by * kB)) * tdy : kInf;
    const double dtbx = kB * tdx, dtby = kB * tdy;
    double tb = 0.;  // where the beam enters the current block
    // The step as selects (on a tie the y boundary first, as the cell traversal), without a branch
    // on the direction; x + 0. is x.
    const int dbx = sbx, dby = sby * bw;
    for (int block = by * bw + bx;;) {
      if (open[block] != 0 || block == stop_block) break;
      const bool xs = tbx < tby;
      tb = xs ? tbx : tby;
      tbx += xs ? dtbx : 0.;
      tby += xs ? 0. : dtby;
      block += xs ? dbx : dby;
      if (!(tb <= len)) break;
    }
    if (!(tb <= len)) continue;  // the beam ends in blocks with nothing to do
    if (tb < 1.) {
      fast_[nfast++] = {ca, sa, tdx, tdy, len, stop, ix0, iy0};
    } else {
      const double t0 = tb - 0.5;
      fast_[nfast++] = {
          ca, sa, tdx, tdy, len, stop, floorToInt(ox + t0 * ca), floorToInt(oy + t0 * sa)};
    }
  }
  // Amanatides-Woo state of a beam in flight: the next cell to visit (idx, already known to be
  // before the beam's end) and the ray parameters of the next x and y boundaries.
  // From the origin's cell this is traverseGrid's start; from a later cell the boundary
  // parameters are computed from its coordinates.
  auto setup = [&](const FastBeam& f, double& tx, double& ty, double& tdx, double& tdy, int& sx,
                   int& sy) {
    sx = f.ca > 0 ? 1 : -1;
    sy = f.sa > 0 ? w : -w;
    tdx = f.tdx;
    tdy = f.tdy;
    tx = f.ca != 0. ? ((f.ca > 0 ? (f.ix + 1 - ox) : (ox - f.ix)) * tdx) : kInf;
    ty = f.sa != 0. ? ((f.sa > 0 ? (f.iy + 1 - oy) : (oy - f.iy)) * tdy) : kInf;
  };
  // The rest of a beam, one cell at a time (as traverseGrid: on a tie the y boundary first).
  auto finish = [&](double tx, double ty, double tdx, double tdy, int sx, int sy, double len,
                    int idx, int stop) {
    for (;;) {
      visit(idx);
      double t;
      if (tx < ty) {
        t = tx;
        tx += tdx;
        idx += sx;
      } else {
        t = ty;
        ty += tdy;
        idx += sy;
      }
      if (!(t <= len) || idx == stop) return;
    }
  };
  std::size_t next = 0;
  // Next beam with at least one cell to mark, or null.
  auto fetch = [&]() -> const FastBeam* {
    while (next < nfast) {
      const FastBeam& f = fast_[next++];
      if (f.len >= 0. && f.stop != f.iy * w + f.ix) return &f;
    }
    return nullptr;
  };
#if defined(__SSE2__)
  // Two beams at a time in the lanes of SSE2 registers: the step is a compare and masked adds
  // (the same additions as the scalar step, so the same cells), without a branch per cell.
  alignas(16) double TX[2], TY[2], TDX[2], TDY[2], LEN[2];
  alignas(16) std::int64_t IDX[2], SX[2], SY[2];
  int STOP[2];
  auto load = [&](int j, const FastBeam& f) {
    int sx, sy;
    setup(f, TX[j], TY[j], TDX[j], TDY[j], sx, sy);
    SX[j] = sx;
    SY[j] = sy;
    LEN[j] = f.len;
    IDX[j] = f.iy * w + f.ix;
    STOP[j] = f.stop;
  };
  const FastBeam* b0 = fetch();
  const FastBeam* b1 = b0 ? fetch() : nullptr;
  if (b0) load(0, *b0);
  if (b1) load(1, *b1);
  bool on[2] = {b0 != nullptr, b1 != nullptr};
  while (on[0] && on[1]) {
    __m128d tx = _mm_load_pd(TX), ty = _mm_load_pd(TY);
    const __m128d tdx = _mm_load_pd(TDX), tdy = _mm_load_pd(TDY), len = _mm_load_pd(LEN);
    __m128i idx = _mm_load_si128(reinterpret_cast<const __m128i*>(IDX));
    const __m128i sx = _mm_load_si128(reinterpret_cast<const __m128i*>(SX));
    const __m128i sy = _mm_load_si128(reinterpret_cast<const __m128i*>(SY));
    int i0 = static_cast<int>(IDX[0]), i1 = static_cast<int>(IDX[1]);
    const int s0 = STOP[0], s1 = STOP[1];
    int done;
    for (;;) {
      visit(i0);
      visit(i1);
      const __m128d m = _mm_cmplt_pd(tx, ty);
      const __m128d t = _mm_min_pd(tx, ty);  // tx < ty ? tx : ty
      tx = _mm_add_pd(tx, _mm_and_pd(m, tdx));
      ty = _mm_add_pd(ty, _mm_andnot_pd(m, tdy));
      const __m128i mi = _mm_castpd_si128(m);
      idx = _mm_add_epi64(idx, _mm_or_si128(_mm_and_si128(mi, sx), _mm_andnot_si128(mi, sy)));
      i0 = static_cast<int>(_mm_cvtsi128_si64(idx));
      i1 = static_cast<int>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(idx, idx)));
      done = (_mm_movemask_pd(_mm_cmple_pd(t, len)) ^ 3) | (i0 == s0 ? 1 : 0) | (i1 == s1 ? 2 : 0);
      if (done) break;
    }
    _mm_store_pd(TX, tx);
    _mm_store_pd(TY, ty);
    _mm_store_si128(reinterpret_cast<__m128i*>(IDX), idx);
    for (int j = 0; j < 2; ++j) {
      if (!(done & (1 << j))) continue;
      const FastBeam* f = fetch();
      if (f) {
        load(j, *f);
      } else {
        on[j] = false;
      }
    }
  }
  for (int j = 0; j < 2; ++j)
    if (on[j])
      finish(TX[j], TY[j], TDX[j], TDY[j], static_cast<int>(SX[j]), static_cast<int>(SY[j]), LEN[j],
             static_cast<int>(IDX[j]), STOP[j]);
#endif
  while (const FastBeam* f = fetch()) {
    double tx, ty, tdx, tdy;
    int sx, sy;
    setup(*f, tx, ty, tdx, tdy, sx, sy);
    finish(tx, ty, tdx, tdy, sx, sy, f->len, f->iy * w + f->ix, f->stop);
  }
  const auto hitv = static_cast<float>(params_.logodds_hit);
  for (int idx : hits_) update(idx, hitv, changes);
}

MapPublisher::MapPublisher(const map2d::GridInfo& info)
    : map_(std::make_shared<map2d::Map2D>(info, Cell::Unknown)),
      is_dirty_(static_cast<std::size_t>(info.width) * info.height, 0) {}

void MapPublisher::noteChanges(const std::vector<CellChange>& changes) {
  for (const auto& c : changes) {
    auto& d = is_dirty_[static_cast<std::size_t>(c.index)];
    if (!d) {
      d = 1;
      dirty_.push_back(c.index);
    }
  }
}

void MapPublisher::publish(const std::vector<std::int8_t>& states, double now) {
  stamp_ = now;
  if (dirty_.empty()) return;
  if (map_.use_count() > 1) {  // a reader holds the current snapshot: leave it alone
    map_ = std::make_shared<map2d::Map2D>(*map_);
    ++copies_;
  }
  const int w = map_->width();
  for (int idx : dirty_) {
    map_->set(idx % w, idx / w, static_cast<Cell>(states[static_cast<std::size_t>(idx)]));
    is_dirty_[static_cast<std::size_t>(idx)] = 0;
  }
  dirty_.clear();
}

}  // namespace tmrrt::sim
