#include "tmrrt/sim/coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tmrrt/sim/grid_ray.h"

namespace tmrrt::sim {

CoverageTracker::CoverageTracker(const World& world, const Observability& obs, std::size_t robots,
                                 const LidarParams& lidar)
    : w_(world.width()),
      h_(world.height()),
      bw_((world.width() + (1 << kBlockBits) - 1) >> kBlockBits),
      bh_((world.height() + (1 << kBlockBits) - 1) >> kBlockBits),
      blocked_(world.blockedGrid()),
      res_(world.resolution()),
      origin_x_(world.info().origin_x),
      origin_y_(world.info().origin_y),
      range_min_(lidar.range_min),
      gap_t_(lidar.beams / (2. * M_PI)) {
  const std::size_t n = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
  const std::size_t blocks = static_cast<std::size_t>(bw_) * static_cast<std::size_t>(bh_);
  kind_.assign(n, kNone);
  seen_in_block_.assign(blocks, 0);
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + x;
      if (c < obs.seen.size() && obs.seen[c]) {
        kind_[c] = obs.observable[c] ? kObservable : kSeen;
        ++seen_in_block_[block(x, y)];
        ++seen_total_;
        if (kind_[c] == kObservable) cells_.push_back(static_cast<int>(c));
      }
    }
  mine_.assign(robots, std::vector<std::uint8_t>(n, 0));
  left_.assign(robots, seen_in_block_);
  any_.assign(n, 0);
  robot_covered_.assign(robots, 0);
  last_.assign(robots, LastScan{});
}

double CoverageTracker::overlap() const {
  if (covered_ == 0) return 0.;
  std::size_t own = 0;
  for (std::size_t c : robot_covered_) own += c;
  return static_cast<double>(own) / static_cast<double>(covered_) - 1.;
}

void CoverageTracker::mark(std::size_t r, std::size_t c, std::size_t b) {
  const std::uint8_t kind = kind_[c];
  std::uint8_t& mine = mine_[r][c];
  if (kind == kNone || mine) return;
  mine = 1;
  --left_[r][b];
  if (kind == kObservable) ++robot_covered_[r];
  if (any_[c]) return;
  any_[c] = 1;
  ++seen_covered_;
  if (kind == kObservable) ++covered_;
}

void CoverageTracker::sweep(std::size_t r, double ox, double oy, double dx, double dy,
                            double max_t) {
  // Amanatides-Woo at two scales: over the 8 x 8 blocks, and over the cells of the blocks in which
  // the robot still has cells to observe. max_t is where the LiDAR found the first blocked cell,
  // so the walk needs no wall test. Every boundary parameter is taken from the ray's origin.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr int kB = 1 << kBlockBits;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double ix_d = dx != 0. ? 1. / dx : kInf, iy_d = dy != 0. ? 1. / dy : kInf;
  const double tdx = std::abs(ix_d), tdy = std::abs(iy_d);
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const std::uint16_t* const left = left_[r].data();
  // Parameter where the ray leaves cell index i along an axis (cell units; scale kB for blocks).
  auto leave = [](int i, int step, double o, double inv, double scale) {
    return inv == kInf || inv == -kInf ? kInf : ((i + (step > 0)) * scale - o) * inv;
  };
  int bx = floorToInt(ox) >> kBlockBits, by = floorToInt(oy) >> kBlockBits;
  double btx = leave(bx, sx, ox, ix_d, kB), bty = leave(by, sy, oy, iy_d, kB);
  double t_in = 0.;
  while (t_in <= max_t) {
    if (static_cast<unsigned>(bx) >= static_cast<unsigned>(bw_) ||
        static_cast<unsigned>(by) >= static_cast<unsigned>(bh_))
      return;
    const std::size_t b = static_cast<std::size_t>(by) * static_cast<std::size_t>(bw_) + bx;
    const double t_out = std::min(btx, bty);
    if (left[b] != 0)
      walkBlock(r, b, bx, by, ox, oy, dx, dy, t_in, std::min(t_out, max_t), x_major);
    // Next block.
    if (btx < bty) {
      t_in = btx, btx += tdx * kB, bx += sx;
    } else {
      t_in = bty, bty += tdy * kB, by += sy;
    }
  }
}

void CoverageTracker::walkBlock(std::size_t r, std::size_t b, int bx, int by, double ox, double oy,
                                double dx, double dy, double t_in, double t_end, bool x_major) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr int kB = 1 << kBlockBits;
  const int x0 = bx * kB, y0 = by * kB;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double ix_d = dx != 0. ? 1. / dx : kInf, iy_d = dy != 0. ? 1. / dy : kInf;
  const double tdx = std::abs(ix_d), tdy = std::abs(iy_d);
  int ix = std::clamp(floorToInt(ox + t_in * dx), x0, x0 + kB - 1);
  int iy = std::clamp(floorToInt(oy + t_in * dy), y0, y0 + kB - 1);
  double tx = dx != 0. ? ((ix + (sx > 0)) - ox) * ix_d : kInf;
  double ty = dy != 0. ? ((iy + (sy > 0)) - oy) * iy_d : kInf;
  double t = t_in;
  while (t <= t_end && ix >= x0 && ix < x0 + kB && iy >= y0 && iy < y0 + kB) {
    if (ix >= w_ || iy >= h_) return;
    mark(r, static_cast<std::size_t>(iy) * static_cast<std::size_t>(w_) + ix, b);
    if (t >= gap_t_) {
      // Beyond gap_t_ neighbouring beams are more than a cell apart: the cells beside the ray
      // (across its minor axis) lie in the beam's sector too.
      for (int side : {-1, 1}) {
        const int nx = x_major ? ix : ix + side, ny = x_major ? iy + side : iy;
        if (static_cast<unsigned>(nx) >= static_cast<unsigned>(w_) ||
            static_cast<unsigned>(ny) >= static_cast<unsigned>(h_))
          continue;
        const std::size_t c = static_cast<std::size_t>(ny) * static_cast<std::size_t>(w_) + nx;
        if (!blocked_[c]) mark(r, c, block(nx, ny));
      }
    }
    if (tx < ty) {
      t = tx, tx += tdx, ix += sx;
    } else {
      t = ty, ty += tdy, iy += sy;
    }
  }
}

void CoverageTracker::observe(std::size_t r, const Pose2D& pose, const Scan& scan) {
  // The same beams from the same pose observe nothing new (a robot standing still).
  LastScan& last = last_[r];
  if (last.pose.x == pose.x && last.pose.y == pose.y && last.pose.yaw == pose.yaw &&
      last.ranges == scan.true_ranges)
    return;
  last.pose = pose;
  last.ranges = scan.true_ranges;
  const double ox = (pose.x - origin_x_) / res_, oy = (pose.y - origin_y_) / res_;
  const std::size_t beams = scan.true_ranges.size();
  if (cos_.size() != beams || increment_ != scan.angle_increment) {
    increment_ = scan.angle_increment;
    cos_.resize(beams);
    sin_.resize(beams);
    for (std::size_t i = 0; i < beams; ++i) {
      cos_[i] = std::cos(static_cast<double>(i) * increment_);
      sin_[i] = std::sin(static_cast<double>(i) * increment_);
    }
  }
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  for (std::size_t i = 0; i < beams; ++i) {
    const double range = scan.true_ranges[i];  // [m]
    if (range < range_min_) continue;          // no return: the mapper marks nothing
    sweep(r, ox, oy, cy * cos_[i] - sy * sin_[i], sy * cos_[i] + cy * sin_[i], range / res_);
  }
}

}  // namespace tmrrt::sim
