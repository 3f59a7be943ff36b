#include "tmrrt/sim/lidar.h"

#include <cmath>
#include <limits>

#include "tmrrt/sim/grid_ray.h"

namespace tmrrt::sim {

double castRay(const World& world, double ox, double oy, double dx, double dy, double max_t) {
  // Sphere tracing on the truth's clearance: from a point in cell c, no blocked cell is closer than
  // clearance(c) - sqrt(2) cells (both cells' half diagonals), so the ray may jump that far. Within
  // kNear cells of a wall the exact traversal takes over for kBurst cells, then jumping resumes.
  // (Any safe jump keeps the result exact; kNear only trades waves for burst steps: 1 cell was
  // faster than 2 or 0.5 on 3_map_b.)
  constexpr double kNear = 1.;  // [cells] jump only when the safe distance is at least this
  constexpr int kBurst = 6;     // [cells] exact traversal steps before trying to jump again
  const double inv_res = 1. / world.resolution();
  double t = 0.;
  while (t <= max_t) {
    const double px = ox + t * dx, py = oy + t * dy;
    const double safe =
        world.clearance(static_cast<int>(std::floor(px)), static_cast<int>(std::floor(py))) *
            inv_res -
        M_SQRT2;
    if (safe >= kNear) {
      t += safe;
      continue;
    }
    int left = kBurst;
    double t_end = -1.;  // entry parameter of the blocked cell, or where the burst stopped
    bool blocked = false;
    traverseGrid(px, py, dx, dy, max_t - t, [&](int ix, int iy, double tl) {
      if (world.blocked(ix, iy)) {
        t_end = tl;
        blocked = true;
        return false;
      }
      if (left-- == 0) {
        t_end = tl;
        return false;
      }
      return true;
    });
    if (blocked) return t + t_end;
    if (t_end < 0.) break;  // reached max_t
    t += t_end;
  }
  return std::numeric_limits<double>::infinity();
}

namespace {

/// castRay for many rays at once, in waves: each wave makes one sphere-tracing jump of every ray
/// in flight (independent iterations without a data-dependent branch, so that the latency of one
/// ray's clearance read overlaps the others'), then runs the traversal bursts of the rays that came
/// too close to a wall. Every ray takes the same steps as castRay, so the results agree bit for
/// bit.
class RayCaster {
 public:
  void cast(const World& world, double ox, double oy, const double* dxs, const double* dys, int n,
            double max_t, double* out) {
    constexpr double kNear = 1.;
    constexpr int kBurst = 6;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double inv_res = 1. / world.resolution();
    const int w = world.width(), h = world.height();
    const float* const clear = world.clearanceGrid();
    const std::uint8_t* const blocked_cells = world.blockedGrid();
    const auto un = static_cast<std::size_t>(n);
    t_.assign(un, 0.);
    px_.resize(un);
    py_.resize(un);
    live_.resize(un);
    near_.resize(un);
    for (int i = 0; i < n; ++i) live_[static_cast<std::size_t>(i)] = i;
    std::size_t nlive = un;
    // How far [cells] a ray at (px, py) may jump without passing a wall: World::clearance of
    // (floor(px), floor(py)) less a cell diagonal; 0 clearance outside the map.
    auto safeJump = [&](double px, double py) {
      const int cx = floorToInt(px), cy = floorToInt(py);
      const bool in = static_cast<unsigned>(cx) < static_cast<unsigned>(w) &&
                      static_cast<unsigned>(cy) < static_cast<unsigned>(h);
      const double c =
          in ? clear[static_cast<std::size_t>(cy + 1) * static_cast<std::size_t>(w + 2) +
                     static_cast<std::size_t>(cx + 1)]
             : 0.f;
      return c * inv_res - M_SQRT2;
    };
    // The first wave's jump is the same for every ray (all start at the origin, t = 0): one
    // clearance read for all of them. When it is too short, the general loop sends them to bursts.
    if (const double safe = safeJump(ox, oy); 0. <= max_t && safe >= kNear)
      for (std::size_t k = 0; k < un; ++k) t_[k] = 0. + safe;
    while (nlive > 0) {
      // Jumps: rays still farther than kNear from any wall advance; the others go to a burst.
      std::size_t keep = 0, nnear = 0;
      for (std::size_t k = 0; k < nlive; ++k) {
        const int r = live_[k];
        const auto ur = static_cast<std::size_t>(r);
        const double t = t_[ur];
        if (!(t <= max_t)) {
          out[r] = kInf;
          continue;
        }
        const double px = ox + t * dxs[r], py = oy + t * dys[r];
        const double safe = safeJump(px, py);
        const bool jump = safe >= kNear;
        t_[ur] = t + (jump ? safe : 0.);  // t + 0 is t
        px_[ur] = px;
        py_[ur] = py;
        live_[keep] = r;
        near_[nnear] = r;
        keep += jump;
        nnear += !jump;
      }
      // Bursts: traverseGrid(px, py, dx, dy, max_t - t) for kBurst cells at most.
      for (std::size_t k = 0; k < nnear; ++k) {
        const int r = near_[k];
        const auto ur = static_cast<std::size_t>(r);
        const double t = t_[ur];
        int left = kBurst;
        double t_end = -1.;
        bool blocked = false;
        traverseGrid(px_[ur], py_[ur], dxs[r], dys[r], max_t - t, [&](int ix, int iy, double tl) {
          if (static_cast<unsigned>(ix) >= static_cast<unsigned>(w) ||
              static_cast<unsigned>(iy) >= static_cast<unsigned>(h) ||
              blocked_cells[static_cast<std::size_t>(iy) * static_cast<std::size_t>(w) +
                            static_cast<std::size_t>(ix)]) {  // World::blocked
            t_end = tl;
            blocked = true;
            return false;
          }
          if (left-- == 0) {
            t_end = tl;
            return false;
          }
          return true;
        });
        if (blocked) {
          out[r] = t + t_end;
        } else if (t_end < 0.) {
          out[r] = kInf;  // reached max_t
        } else {
          t_[ur] = t + t_end;
          live_[keep++] = r;
        }
      }
      nlive = keep;
    }
  }

 private:
  std::vector<double> t_, px_, py_;
  std::vector<int> live_, near_;
};

}  // namespace

Lidar::Lidar(const LidarParams& params) : params_(params) {
  for (int i = 0; i < params_.beams; ++i) {
    cos_.push_back(std::cos(2. * M_PI * i / params_.beams));
    sin_.push_back(std::sin(2. * M_PI * i / params_.beams));
  }
}

void Lidar::scan(const World& world, const Pose2D& pose, const std::vector<Disc>& others,
                 std::mt19937_64* rng, Scan& out) const {
  const int n = params_.beams;
  out.angle_increment = 2. * M_PI / n;
  out.range_max = params_.range_max;
  out.ranges.assign(static_cast<std::size_t>(n), static_cast<float>(params_.range_max));
  out.hit.assign(static_cast<std::size_t>(n), 0);
  out.true_ranges.assign(static_cast<std::size_t>(n), static_cast<float>(params_.range_max));
  const double res = world.resolution();
  const double ox = (pose.x - world.info().origin_x) / res;
  const double oy = (pose.y - world.info().origin_y) / res;
  const double max_t = params_.range_max / res;
  // Per-thread scratch, reused from scan to scan.
  thread_local std::vector<Disc> near;
  thread_local std::vector<double> dxs, dys, t_hits;
  near.clear();
  // Discs that can intersect a beam within range.
  for (const auto& d : others) {
    const double dx = d.x - pose.x, dy = d.y - pose.y;
    if (std::hypot(dx, dy) < params_.range_max + d.radius) near.push_back(d);
  }
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  std::normal_distribution<double> noise(0., params_.range_noise_std);
  dxs.resize(static_cast<std::size_t>(n));
  dys.resize(dxs.size());
  t_hits.resize(dxs.size());
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    dxs[k] = cy * cos_[k] - sy * sin_[k];
    dys[k] = sy * cos_[k] + cy * sin_[k];
  }
  thread_local RayCaster caster;
  caster.cast(world, ox, oy, dxs.data(), dys.data(), n, max_t, t_hits.data());
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double dx = dxs[k], dy = dys[k];
    double range = params_.range_max;
    bool hit = false, on_robot = false;
    const double t_hit = t_hits[k];
    if (t_hit <= max_t) {
      range = t_hit * res;
      hit = true;
    }
    for (const auto& d : near) {
      // |p + t u - c|^2 = r^2, smallest t > 0.
      const double px = pose.x - d.x, py = pose.y - d.y;
      const double b = px * dx + py * dy;
      const double c = px * px + py * py - d.radius * d.radius;
      const double disc = b * b - c;
      if (disc < 0.) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0. && t < range) {
        range = t;
        hit = true;
        on_robot = true;
      }
    }
    out.true_ranges[k] = static_cast<float>(std::min(range, params_.range_max));
    if (hit && params_.range_noise_std > 0. && rng != nullptr) range += noise(*rng);
    if (hit && range < params_.range_min) continue;  // too close: no return
    if (range > params_.range_max) {
      range = params_.range_max;
      hit = false;
    }
    out.ranges[static_cast<std::size_t>(i)] = static_cast<float>(range);
    out.hit[static_cast<std::size_t>(i)] = hit ? (on_robot ? kHitRobot : kHitObstacle) : 0;
  }
}

}  // namespace tmrrt::sim
