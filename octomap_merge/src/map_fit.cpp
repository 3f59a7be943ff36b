// MapScorer's wall fits: ICP polish, least-squares (chamfer) and block-jackknife spreads.
#include "map_search.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "tmrrt/octomap_merge/pose2d.h"

namespace tmrrt::octomap_merge::detail {
namespace {

using PointPairs = std::vector<std::pair<cv::Point2d, cv::Point2d>>;

/// Closed-form rigid fit r = R(theta) p + u of the pairs (p, r) whose `skip` entry is false.
bool rigidFit(const PointPairs& pr, const std::vector<int>& block, int skip, double& theta,
              cv::Point2d& u) {
  cv::Point2d pm(0., 0.), rm(0., 0.);
  int n = 0;
  for (std::size_t i = 0; i < pr.size(); ++i)
    if (block[i] != skip) {
      pm += pr[i].first;
      rm += pr[i].second;
      ++n;
    }
  if (n < 10) return false;
  pm /= n;
  rm /= n;
  double sdot = 0., scross = 0.;
  for (std::size_t i = 0; i < pr.size(); ++i)
    if (block[i] != skip) {
      const cv::Point2d a = pr[i].first - pm, b = pr[i].second - rm;
      sdot += a.x * b.x + a.y * b.y;
      scross += a.x * b.y - a.y * b.x;
    }
  theta = std::atan2(scross, sdot);
  u = cv::Point2d(rm.x - (std::cos(theta) * pm.x - std::sin(theta) * pm.y),
                  rm.y - (std::sin(theta) * pm.x + std::cos(theta) * pm.y));
  return true;
}

}  // namespace

void MapScorer::matchWalls(const Candidate& c, float tau, PointPairs& pr) const {
  pr.clear();
  if (ref_wall_pts_.empty()) return;
  const int w = ref_dist_.cols, h = ref_dist_.rows;
  const double cs = std::cos(c.theta), sn = std::sin(c.theta);
  for (std::size_t i = 0; i < wall_.size(); ++i) {
    const cv::Point2f& p = wall_[i];
    const double qx = cs * p.x - sn * p.y + c.u.x, qy = sn * p.x + cs * p.y + c.u.y;
    const int x = cvRound(qx), y = cvRound(qy);
    if (x < 0 || y < 0 || x >= w || y >= h || ref_dist_.at<float>(y, x) > tau) continue;
    if (oppositeSide(i, static_cast<float>(cs), static_cast<float>(sn), x, y)) continue;
    const cv::Point& r = ref_wall_pts_[ref_label_.at<int>(y, x) - 1];
    pr.emplace_back(cv::Point2d(p.x, p.y), cv::Point2d(r.x, r.y));
  }
}

Candidate MapScorer::polish(Candidate c) const {
  PointPairs pr;
  for (int it = 0; it < 30; ++it) {
    matchWalls(c, it < 10 ? 3.f : 2.f, pr);  // [cells] correspondence gate
    double th;
    cv::Point2d u;
    if (!rigidFit(pr, std::vector<int>(pr.size(), 0), -1, th, u)) break;
    const bool done = std::abs(th - c.theta) < 1e-5 && cv::norm(u - c.u) < 1e-3;
    c.theta = th;
    c.u = u;
    if (done && it >= 10) break;
  }
  return c;
}

namespace {

/// Bilinear value and gradient of a CV_32F image at (x, y) [pixels]; false outside.
bool sampleGrad(const cv::Mat& d, double x, double y, double& v, double& gx, double& gy) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= d.cols || y0 + 1 >= d.rows) return false;
  const double fx = x - x0, fy = y - y0;
  const float* r0 = d.ptr<float>(y0);
  const float* r1 = d.ptr<float>(y0 + 1);
  const double d00 = r0[x0], d01 = r0[x0 + 1], d10 = r1[x0], d11 = r1[x0 + 1];
  v = (1 - fy) * ((1 - fx) * d00 + fx * d01) + fy * ((1 - fx) * d10 + fx * d11);
  gx = (1 - fy) * (d01 - d00) + fy * (d11 - d10);
  gy = (1 - fx) * (d10 - d00) + fx * (d11 - d01);
  return true;
}

}  // namespace

int MapScorer::chamferSystem(const Candidate& c, cv::Matx33d& a, cv::Vec3d& b, double& rss) const {
  constexpr double kGate = 2.;  // [cells]
  a = cv::Matx33d::zeros();
  b = cv::Vec3d(0., 0., 0.);
  rss = 0.;
  int n = 0;
  if (ref_wall_pts_.empty() || wall_.empty()) return 0;
  const double cs = std::cos(c.theta), sn = std::sin(c.theta);
  auto add = [&](const cv::Vec3d& j, double r) {
    a += j * j.t();
    b += j * r;
    rss += r * r;
    ++n;
  };
  double v, gx, gy;
  for (const auto& p : wall_) {  // moving walls into the reference's distance transform
    const double qx = cs * p.x - sn * p.y + c.u.x, qy = sn * p.x + cs * p.y + c.u.y;
    if (!sampleGrad(ref_dt_, qx, qy, v, gx, gy) || v > kGate) continue;
    const double dqx = -sn * p.x - cs * p.y, dqy = cs * p.x - sn * p.y;  // dq / dtheta
    add(cv::Vec3d(gx * dqx + gy * dqy, gx, gy), v);
  }
  for (const auto& r : ref_wall_pts_) {  // reference walls into the moving distance transform
    const double dx = r.x - c.u.x, dy = r.y - c.u.y;
    const double px = cs * dx + sn * dy, py = -sn * dx + cs * dy;  // R^T (r - u)
    if (!sampleGrad(mov_dt_, px + c_.x, py + c_.y, v, gx, gy) || v > kGate) continue;
    const double dpx = -sn * dx + cs * dy, dpy = -cs * dx - sn * dy;  // dp / dtheta
    // dp / du = -R^T: g^T (-R^T) = -(R g)^T.
    add(cv::Vec3d(gx * dpx + gy * dpy, -(cs * gx - sn * gy), -(sn * gx + cs * gy)), v);
  }
  return n;
}

MapScorer::Spread MapScorer::fitSpread(const Candidate& c) const {
  cv::Matx33d a;
  cv::Vec3d b;
  double rss;
  Spread out;
  const int n = chamferSystem(c, a, b, rss);
  if (n < 10) return out;
  cv::Matx33d inv;
  if (cv::invert(a, inv, cv::DECOMP_CHOLESKY) == 0.) return out;
  const double s2 = rss / (n - 3);
  out.theta = std::sqrt(std::max(0., s2 * inv(0, 0)));
  out.position = std::sqrt(std::max(0., s2 * (inv(1, 1) + inv(2, 2))));
  out.valid = true;
  return out;
}

double MapScorer::weakestConstraint(const Candidate& c) const {
  const float cs = static_cast<float>(std::cos(c.theta)),
              sn = static_cast<float>(std::sin(c.theta));
  double sxx = 0., sxy = 0., syy = 0.;
  for (std::size_t i = 0; i < wall_.size(); ++i) {
    const cv::Point2f& p = wall_[i];
    const int x = cvRound(cs * p.x - sn * p.y + c.u.x), y = cvRound(sn * p.x + cs * p.y + c.u.y);
    if (x < 0 || y < 0 || x >= ref_near3_.cols || y >= ref_near3_.rows) continue;
    if (!ref_near3_.ptr<std::uint8_t>(y)[x] || oppositeSide(i, cs, sn, x, y)) continue;
    const cv::Point2f& n = wall_side_[i];
    const double nx = cs * n.x - sn * n.y, ny = sn * n.x + cs * n.y;
    sxx += nx * nx;
    sxy += nx * ny;
    syy += ny * ny;
  }
  // Smaller eigenvalue of [[sxx, sxy], [sxy, syy]].
  const double m = 0.5 * (sxx + syy), d = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  return m - d;
}

MapScorer::Spread MapScorer::jackknife(const Candidate& c, int blocks) const {
  PointPairs pr;
  matchWalls(c, 2.f, pr);
  Spread out;
  if (pr.size() < 20) return out;
  // Blocks: angular sectors around the matched points' centroid (moving frame), so that each block
  // is one part of the overlap and neighbouring (correlated) points stay together.
  cv::Point2d pm(0., 0.);
  for (const auto& q : pr) pm += q.first;
  pm /= static_cast<double>(pr.size());
  std::vector<int> block(pr.size());
  for (std::size_t i = 0; i < pr.size(); ++i) {
    const cv::Point2d d = pr[i].first - pm;
    const double a = std::atan2(d.y, d.x) + M_PI;  // [0, 2 pi]
    block[i] = std::min(blocks - 1, static_cast<int>(a / (2. * M_PI) * blocks));
  }
  double th0;
  cv::Point2d u0;
  if (!rigidFit(pr, block, -1, th0, u0)) return out;
  std::vector<double> ths;
  std::vector<cv::Point2d> us;
  for (int b = 0; b < blocks; ++b) {
    double th;
    cv::Point2d u;
    if (!rigidFit(pr, block, b, th, u)) continue;
    ths.push_back(Pose2D::wrapAngle(th - th0));
    us.push_back(u - u0);
  }
  const int k = static_cast<int>(ths.size());
  if (k < 2) return out;
  double mt = 0.;
  cv::Point2d mu(0., 0.);
  for (int i = 0; i < k; ++i) {
    mt += ths[i];
    mu += us[i];
  }
  mt /= k;
  mu /= k;
  double vt = 0., vu = 0.;
  for (int i = 0; i < k; ++i) {
    vt += (ths[i] - mt) * (ths[i] - mt);
    const cv::Point2d d = us[i] - mu;
    vu += d.x * d.x + d.y * d.y;
  }
  out.theta = std::sqrt((k - 1.) / k * vt);
  out.position = std::sqrt((k - 1.) / k * vu);
  // Each corner q (relative to c_) lands at R(th) q + u: its spread over the leave-one-out fits.
  for (const cv::Point2d& q : corners_) {
    std::vector<cv::Point2d> at(k);
    cv::Point2d m(0., 0.);
    for (int i = 0; i < k; ++i) {
      const double t = th0 + ths[i], cs = std::cos(t), sn = std::sin(t);
      at[i] = cv::Point2d(cs * q.x - sn * q.y, sn * q.x + cs * q.y) + u0 + us[i];
      m += at[i];
    }
    m /= k;
    double v = 0.;
    for (const auto& a : at) v += (a - m).dot(a - m);
    out.far = std::max(out.far, std::sqrt((k - 1.) / k * v));
  }
  out.valid = true;
  return out;
}

}  // namespace tmrrt::octomap_merge::detail
