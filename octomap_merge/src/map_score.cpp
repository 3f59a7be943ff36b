// MapScorer: the map score of a candidate (point-sampled, for the local search) and the exact
// overlay counts (warped images).
#include "map_search.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge::detail {
namespace {

constexpr int kFreeStride = 3;  ///< [cells] moving free cells are sampled every 3rd row / column
constexpr int kMinConflictGroup = 4;  ///< [cells] smallest group of conflict cells that counts
constexpr double kNearHit = 0.5;      ///< reward of a moving wall cell next to (not on) a wall
constexpr std::uint8_t kNear = 1, kFarFree = 2, kOnWall = 3;

}  // namespace

cv::Mat near3(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return out;
}

cv::Mat near5(const cv::Mat& mask) {
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  return out;
}

void freeSide(const cv::Mat& state, cv::Mat& nx, cv::Mat& ny) {
  cv::Mat f, b;
  cv::Mat(state == kStateFree).convertTo(f, CV_32F, 1. / 255.);
  cv::GaussianBlur(f, b, cv::Size(7, 7), 1.0, 1.0, cv::BORDER_REPLICATE);
  cv::Sobel(b, nx, CV_32F, 1, 0, 3);
  cv::Sobel(b, ny, CV_32F, 0, 1, 3);
  cv::Mat mag;
  cv::magnitude(nx, ny, mag);
  cv::max(mag, 1e-3f, mag);  // below: no direction (components ~0 after the division)
  cv::divide(nx, mag, nx);
  cv::divide(ny, mag, ny);
}

MapScorer::MapScorer(const cv::Mat& ref_state, const cv::Mat& mov_state, double free_weight,
                     double conflict_weight, double scatter_weight)
    : free_w_(free_weight), conflict_w_(conflict_weight), scatter_w_(scatter_weight) {
  const cv::Mat ref_wall = ref_state == kStateOccupied;
  const cv::Mat ref_near = near3(ref_wall);
  label_ = cv::Mat(ref_state.size(), CV_8U, cv::Scalar(0));
  label_.setTo(kFarFree, (ref_state == kStateFree) & ~near5(ref_wall));
  label_.setTo(kNear, ref_near);
  label_.setTo(kOnWall, ref_wall);
  wall_ref_ = ref_wall;
  ref_near3_ = ref_near;
  ref_state_ = ref_state;
  mov_state_ = mov_state;
  ref_far_free_ = (ref_state == kStateFree) & ~near5(ref_wall);
  cv::findNonZero(ref_wall, ref_wall_pts_);  // raster order, as distanceTransform's labels
  if (!ref_wall_pts_.empty())
    cv::distanceTransform(~ref_wall, ref_dist_, ref_label_, cv::DIST_L2, cv::DIST_MASK_5,
                          cv::DIST_LABEL_PIXEL);
  const cv::Mat mov_wall = mov_state == kStateOccupied;
  const cv::Mat mov_far_free = (mov_state == kStateFree) & ~near5(mov_wall);
  if (!ref_wall_pts_.empty())
    cv::distanceTransform(~ref_wall, ref_dt_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(~mov_wall, mov_dt_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<cv::Point> pts;
  cv::findNonZero(mov_wall, pts);
  if (pts.empty()) return;
  cv::Point2d s(0., 0.);
  for (const auto& p : pts) s += cv::Point2d(p.x, p.y);
  c_ = s / static_cast<double>(pts.size());
  for (const auto& p : pts) wall_.emplace_back(p.x - c_.x, p.y - c_.y);
  freeSide(ref_state, ref_side_x_, ref_side_y_);
  {
    cv::Mat mx, my;
    freeSide(mov_state, mx, my);
    for (const auto& p : pts) wall_side_.emplace_back(mx.at<float>(p), my.at<float>(p));
  }
  {
    std::vector<cv::Point> known;
    cv::findNonZero(mov_state != kStateUnknown, known);
    const cv::Rect box = cv::boundingRect(known);
    for (const cv::Point2d q : {cv::Point2d(box.x, box.y), cv::Point2d(box.x + box.width, box.y),
                                cv::Point2d(box.x, box.y + box.height),
                                cv::Point2d(box.x + box.width, box.y + box.height)})
      corners_.push_back(q - c_);
  }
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
  for (std::size_t i = 0; i < wall_.size(); ++i) {
    const cv::Point2f& p = wall_[i];
    const int x = cvRound(c * p.x - s * p.y + ux), y = cvRound(s * p.x + c * p.y + uy);
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    const std::uint8_t l = label_.ptr<std::uint8_t>(y)[x];
    if ((l == kOnWall || l == kNear) && oppositeSide(i, c, s, x, y)) continue;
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
  return hits + kNearHit * near - kSearchConflict * wall_conf +
         kFreeStride * kFreeStride * (free_w_ * free_ok - kSearchConflict * free_conf);
}

MatchTerms MapScorer::evaluate(double theta, const cv::Point2d& u) const {
  const double cs = std::cos(theta), sn = std::sin(theta);
  // The reference region the moving map covers (its image corners placed at (theta, u)), plus the
  // 2-cell neighbourhoods the counts look at.
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const cv::Point2d q :
       {cv::Point2d(0, 0), cv::Point2d(mov_state_.cols, 0), cv::Point2d(0, mov_state_.rows),
        cv::Point2d(mov_state_.cols, mov_state_.rows)}) {
    const double px = q.x - c_.x, py = q.y - c_.y;
    const double rx = cs * px - sn * py + u.x, ry = sn * px + cs * py + u.y;
    x0 = std::min(x0, rx);
    y0 = std::min(y0, ry);
    x1 = std::max(x1, rx);
    y1 = std::max(y1, ry);
  }
  MatchTerms t;
  const cv::Rect roi =
      cv::Rect(cvFloor(x0) - 3, cvFloor(y0) - 3, cvCeil(x1 - x0) + 7, cvCeil(y1 - y0) + 7) &
      cv::Rect(0, 0, ref_state_.cols, ref_state_.rows);
  if (roi.empty()) return t;
  // mov_px = R^T (ref_px - u) + c for the ROI's pixels: the inverse map for
  // warpAffine(WARP_INVERSE_MAP), with the ROI offset folded into the translation.
  const double ux = u.x - roi.x, uy = u.y - roi.y;
  const cv::Matx23d m(cs, sn, c_.x - (cs * ux + sn * uy), -sn, cs, c_.y - (-sn * ux + cs * uy));
  cv::Mat mov;
  cv::warpAffine(mov_state_, mov, m, roi.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, cv::Scalar(kStateUnknown));
  const cv::Mat ref = ref_state_(roi), ref_wall = wall_ref_(roi), ref_far_free = ref_far_free_(roi);
  const cv::Mat mov_wall = mov == kStateOccupied;
  const cv::Mat mov_far_free = (mov == kStateFree) & ~near5(mov_wall);
  t.overlap = cv::countNonZero((ref != kStateUnknown) & (mov != kStateUnknown));
  t.free_agree = cv::countNonZero(ref_far_free & mov_far_free);
  // Hits only where both maps see the wall from the same side.
  cv::Mat mx, my;
  freeSide(mov, mx, my);
  const cv::Mat same = (ref_side_x_(roi).mul(mx) + ref_side_y_(roi).mul(my)) >= kOppositeSides;
  t.wall_hits = cv::countNonZero(mov_wall & ref_near3_(roi) & same) +
                cv::countNonZero(ref_wall & near3(mov_wall) & same);
  const cv::Mat c1 = mov_wall & ref_far_free, c2 = ref_wall & mov_far_free;
  t.wall_conflicts = cv::countNonZero(c1) + cv::countNonZero(c2);
  // Structural conflicts: a wall across free space (a line of cells), not an isolated speck that
  // one resampling kept and the other lost.
  if (t.wall_conflicts > 0) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(c1 | c2, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
      const int area = stats.at<int>(i, cv::CC_STAT_AREA);
      if (area >= kMinConflictGroup) t.structural_conflicts += area;
    }
  }
  return t;
}

double MapScorer::exactScore(const MatchTerms& t) const {
  return 0.5 * t.wall_hits + free_w_ * t.free_agree - conflict_w_ * t.structural_conflicts -
         scatter_w_ * (t.wall_conflicts - t.structural_conflicts);
}

Candidate MapScorer::refine(Candidate c, bool fixed_angle) const {
  c.score = score(c.theta, c.u);
  const double deg = M_PI / 180.;
  const double astep[] = {1. * deg, 0.5 * deg, 0.25 * deg, 0.1 * deg};
  const double tstep[] = {2., 1., 0.5, 0.25};
  for (int level = 0; level < 4; ++level) {
    for (int it = 0; it < 40; ++it) {
      Candidate best = c;
      const double da = astep[level], dt = tstep[level];
      const double moves[6][3] = {{da, 0, 0},  {-da, 0, 0}, {0, dt, 0},
                                  {0, -dt, 0}, {0, 0, dt},  {0, 0, -dt}};
      for (const auto& m : moves) {
        if (fixed_angle && m[0] != 0.) continue;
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

Candidate MapScorer::finish(const Candidate& c0) const {
  Candidate r = refine(c0);
  Candidate p = polish(r);
  p.terms = evaluate(p.theta, p.u);
  p.score = exactScore(p.terms);
  r.terms = evaluate(r.theta, r.u);
  r.score = exactScore(r.terms);
  return p.score >= r.score - 0.02 * std::abs(r.score) ? p : r;
}

}  // namespace tmrrt::octomap_merge::detail
