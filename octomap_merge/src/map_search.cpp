#include "map_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge::detail {
namespace {

constexpr int kFreeStride = 3;  ///< [cells] moving free cells are sampled every 3rd row / column
constexpr double kWallConflict = 2.;  ///< penalty per moving wall cell on reference free space
constexpr double kFreeConflict = 2.;  ///< penalty per moving free cell on a reference wall
constexpr double kFreeReward = 0.01;  ///< reward per moving free cell on reference free space
constexpr double kNearHit = 0.5;      ///< reward of a moving wall cell next to (not on) a wall
constexpr std::uint8_t kNear = 1, kFarFree = 2, kOnWall = 3;

cv::Mat near3(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return out;
}

/// Within 2 cells: free space this close to a wall is not evidence against a wall (two resamplings
/// of rotated grids move a wall by up to ~1.5 cells).
cv::Mat near5(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  return out;
}

/// Coarse image: block mean of a 0/255 mask over f x f cells (the image is padded with 0).
cv::Mat blockMean(const cv::Mat& mask, int f) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 0, (f - mask.rows % f) % f, 0, (f - mask.cols % f) % f,
                     cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat fl, out;
  padded.convertTo(fl, CV_32F, 1. / 255.);
  cv::resize(fl, out, cv::Size(padded.cols / f, padded.rows / f), 0., 0., cv::INTER_AREA);
  return out;
}

cv::Mat padTo(const cv::Mat& img, int rows, int cols) {
  cv::Mat out;
  cv::copyMakeBorder(img, out, 0, rows - img.rows, 0, cols - img.cols, cv::BORDER_CONSTANT,
                     cv::Scalar(0));
  return out;
}

double angleDiff(double a, double b) {
  double d = std::fmod(std::abs(a - b), 2. * M_PI);
  return d > M_PI ? 2. * M_PI - d : d;
}

}  // namespace

MapScorer::MapScorer(const cv::Mat& ref_state, const cv::Mat& mov_state) {
  const cv::Mat ref_wall = ref_state == kStateOccupied;
  const cv::Mat ref_near = near3(ref_wall);
  label_ = cv::Mat(ref_state.size(), CV_8U, cv::Scalar(0));
  label_.setTo(kFarFree, (ref_state == kStateFree) & ~near5(ref_wall));
  label_.setTo(kNear, ref_near);
  label_.setTo(kOnWall, ref_wall);
  wall_ref_ = ref_wall;
  ref_state_ = ref_state;
  mov_state_ = mov_state;
  ref_far_free_ = (ref_state == kStateFree) & ~near5(ref_wall);
  const cv::Mat mov_wall = mov_state == kStateOccupied;
  const cv::Mat mov_far_free = (mov_state == kStateFree) & ~near5(mov_wall);
  std::vector<cv::Point> pts;
  cv::findNonZero(mov_wall, pts);
  if (pts.empty()) return;
  cv::Point2d s(0., 0.);
  for (const auto& p : pts) s += cv::Point2d(p.x, p.y);
  c_ = s / static_cast<double>(pts.size());
  for (const auto& p : pts) wall_.emplace_back(p.x - c_.x, p.y - c_.y);
  for (int y = 0; y < mov_far_free.rows; y += kFreeStride) {
    const std::uint8_t* row = mov_far_free.ptr<std::uint8_t>(y);
    for (int x = 0; x < mov_far_free.cols; x += kFreeStride)
      if (row[x]) free_.emplace_back(x - c_.x, y - c_.y);
  }
}

double MapScorer::score(double theta, const cv::Point2d& u) const {
  const float c = static_cast<float>(std::cos(theta)), s = static_cast<float>(std::sin(theta));
  const float ux = static_cast<float>(u.x), uy = static_cast<float>(u.y);
  const int w = label_.cols, h = label_.rows;
  int hits = 0, near = 0, wall_conf = 0, free_conf = 0, free_ok = 0;
  for (const auto& p : wall_) {
    const int x = cvRound(c * p.x - s * p.y + ux), y = cvRound(s * p.x + c * p.y + uy);
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const std::uint8_t l = label_.ptr<std::uint8_t>(y)[x];
    hits += l == kOnWall;
    near += l == kNear;
    wall_conf += l == kFarFree;
  }
  for (const auto& p : free_) {
    const int x = cvRound(c * p.x - s * p.y + ux), y = cvRound(s * p.x + c * p.y + uy);
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const std::uint8_t l = label_.ptr<std::uint8_t>(y)[x];
    free_conf += l == kOnWall;
    free_ok += l == kFarFree;
  }
  return hits + kNearHit * near - kWallConflict * wall_conf +
         kFreeStride * kFreeStride * (kFreeReward * free_ok - kFreeConflict * free_conf);
}

MatchTerms MapScorer::evaluate(double theta, const cv::Point2d& u) const {
  // mov_px = R^T (ref_px - u) + c: the inverse map for warpAffine(WARP_INVERSE_MAP).
  const double cs = std::cos(theta), sn = std::sin(theta);
  const cv::Matx23d m(cs, sn, c_.x - (cs * u.x + sn * u.y), -sn, cs, c_.y - (-sn * u.x + cs * u.y));
  cv::Mat mov;
  cv::warpAffine(mov_state_, mov, m, ref_state_.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, cv::Scalar(kStateUnknown));
  MatchTerms t;
  const cv::Mat mov_wall = mov == kStateOccupied;
  const cv::Mat mov_far_free = (mov == kStateFree) & ~near5(mov_wall);
  t.overlap = cv::countNonZero((ref_state_ != kStateUnknown) & (mov != kStateUnknown));
  t.free_agree = cv::countNonZero(ref_far_free_ & mov_far_free);
  t.wall_hits = cv::countNonZero(mov_wall & near3(wall_ref_)) +
                cv::countNonZero(wall_ref_ & near3(mov_wall));
  t.wall_conflicts = cv::countNonZero(mov_wall & ref_far_free_) +
                     cv::countNonZero(wall_ref_ & mov_far_free);
  return t;
}

Candidate MapScorer::refine(Candidate c) const {
  c.score = score(c.theta, c.u);
  const double deg = M_PI / 180.;
  const double astep[] = {1. * deg, 0.5 * deg, 0.25 * deg, 0.1 * deg};
  const double tstep[] = {2., 1., 0.5, 0.25};
  for (int level = 0; level < 4; ++level) {
    for (int it = 0; it < 40; ++it) {
      Candidate best = c;
      const double da = astep[level], dt = tstep[level];
      const double moves[6][3] = {{da, 0, 0}, {-da, 0, 0}, {0, dt, 0},
                                  {0, -dt, 0}, {0, 0, dt}, {0, 0, -dt}};
      for (const auto& m : moves) {
        const cv::Point2d u = c.u + cv::Point2d(m[1], m[2]);
        const double sc = score(c.theta + m[0], u);
        if (sc > best.score) {
          best = c;
          best.theta = c.theta + m[0];
          best.u = u;
          best.score = sc;
        }
      }
      if (best.score <= c.score) break;
      c = best;
    }
  }
  return c;
}

std::vector<Candidate> rotationSweep(const cv::Mat& ref_state, const cv::Mat& mov_state,
                                     const cv::Point2d& mov_centroid, const EstimationParams& p,
                                     int max_out) {
  const int f = p.coarse_factor;
  const double h = (f - 1) / 2.;  // full-cell coordinate of coarse cell 0's centre
  // Reference: A = near wall (+1) / free away from walls (-2); B = wall (for moving free cells).
  const cv::Mat ref_wall_c = blockMean(ref_state == kStateOccupied, f) > 0.f;
  const cv::Mat ref_near_c = near3(ref_wall_c);
  const cv::Mat ref_free_c = (blockMean(ref_state == kStateFree, f) > 0.5f) & ~ref_near_c;
  cv::Mat a, b;
  ref_near_c.convertTo(a, CV_32F, 1. / 255.);
  cv::Mat ff;
  ref_free_c.convertTo(ff, CV_32F, -kWallConflict / 255.);
  a += ff;
  ref_wall_c.convertTo(b, CV_32F, -kFreeConflict / 255.);
  cv::Mat rfree;
  ref_free_c.convertTo(rfree, CV_32F, kFreeReward * f / 255.);
  b += rfree;
  // Moving: walls and free cells away from walls.
  cv::Mat mw, mf;
  cv::Mat(blockMean(mov_state == kStateOccupied, f) > 0.f).convertTo(mw, CV_32F, 1. / 255.);
  const cv::Mat mov_far_free =
      (mov_state == kStateFree) & ~near5(mov_state == kStateOccupied);
  cv::Mat(blockMean(mov_far_free, f) > 0.5f).convertTo(mf, CV_32F, 1. / 255.);
  const cv::Point2d cc = (mov_centroid - cv::Point2d(h, h)) / f;
  double rmax = 0.;
  for (const cv::Point2d q : {cv::Point2d(0, 0), cv::Point2d(mw.cols, 0),
                              cv::Point2d(0, mw.rows), cv::Point2d(mw.cols, mw.rows)})
    rmax = std::max(rmax, std::hypot(q.x - cc.x, q.y - cc.y));
  const int half = static_cast<int>(std::ceil(rmax)) + 1;
  const int d = 2 * half + 1;
  const cv::Point2d cd(half, half);
  const int px = cv::getOptimalDFTSize(a.cols + d), py = cv::getOptimalDFTSize(a.rows + d);
  cv::Mat fa, fb;
  cv::dft(padTo(a, py, px), fa);
  cv::dft(padTo(b, py, px), fb);

  std::vector<Candidate> all;
  const double step = p.sweep_step_deg * M_PI / 180.;
  const int n = static_cast<int>(std::ceil(2. * M_PI / step - 1e-9));
  cv::Mat rw, rf, frw, frf, s1, s2, corr;
  for (int k = 0; k < n; ++k) {
    const double th = k * step;
    const double cs = std::cos(th), sn = std::sin(th);
    const cv::Matx23d m(cs, -sn, cd.x - (cs * cc.x - sn * cc.y), sn, cs, cd.y - (sn * cc.x + cs * cc.y));
    cv::warpAffine(mw, rw, m, cv::Size(d, d), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0.);
    cv::warpAffine(mf, rf, m, cv::Size(d, d), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0.);
    cv::dft(padTo(rw, py, px), frw);
    cv::dft(padTo(rf, py, px), frf);
    cv::mulSpectrums(fa, frw, s1, 0, true);
    cv::mulSpectrums(fb, frf, s2, 0, true);
    s1 += s2;
    cv::dft(s1, corr, cv::DFT_INVERSE | cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
    for (int peak = 0; peak < 3; ++peak) {
      double mx;
      cv::Point loc;
      cv::minMaxLoc(corr, nullptr, &mx, nullptr, &loc);
      if (mx <= 0.) break;
      const int sx = loc.x < a.cols ? loc.x : loc.x - px;
      const int sy = loc.y < a.rows ? loc.y : loc.y - py;
      Candidate c;
      c.theta = th;
      c.u = cv::Point2d(f * (cd.x + sx) + h, f * (cd.y + sy) + h);
      c.score = mx;
      all.push_back(c);
      cv::circle(corr, loc, 3, cv::Scalar(-1e30), cv::FILLED);
    }
  }
  std::sort(all.begin(), all.end(), [](const Candidate& x, const Candidate& y) {
    return x.score > y.score;
  });
  std::vector<Candidate> out;
  for (const Candidate& c : all) {
    if (static_cast<int>(out.size()) >= max_out) break;
    bool distinct = true;
    for (const Candidate& o : out)
      if (angleDiff(c.theta, o.theta) <= 1.5 * step && cv::norm(c.u - o.u) <= 3. * f) {
        distinct = false;
        break;
      }
    if (distinct) out.push_back(c);
  }
  return out;
}

}  // namespace tmrrt::octomap_merge::detail
