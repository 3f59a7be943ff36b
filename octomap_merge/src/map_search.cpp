// The rotation sweep (FFT correlation of coarse images) and the map search that refines and
// ranks its candidates.
#include "map_search.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge::detail {
namespace {

/// Sweep candidates closer than this in angle [deg] and 3 coarse cells in shift are one candidate
/// (the local refinement moves them to the same optimum).
constexpr double kSweepSameDeg = 6.;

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
  ref_free_c.convertTo(ff, CV_32F, -kSearchConflict / 255.);
  a += ff;
  ref_wall_c.convertTo(b, CV_32F, -kSearchConflict / 255.);
  cv::Mat rfree;
  ref_free_c.convertTo(rfree, CV_32F, p.free_weight * f / 255.);
  b += rfree;
  // Moving: walls and free cells away from walls.
  cv::Mat mw, mf;
  cv::Mat(blockMean(mov_state == kStateOccupied, f) > 0.f).convertTo(mw, CV_32F, 1. / 255.);
  const cv::Mat mov_far_free = (mov_state == kStateFree) & ~near5(mov_state == kStateOccupied);
  cv::Mat(blockMean(mov_far_free, f) > 0.5f).convertTo(mf, CV_32F, 1. / 255.);
  const cv::Point2d cc = (mov_centroid - cv::Point2d(h, h)) / f;
  double rmax = 0.;
  for (const cv::Point2d q : {cv::Point2d(0, 0), cv::Point2d(mw.cols, 0), cv::Point2d(0, mw.rows),
                              cv::Point2d(mw.cols, mw.rows)})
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
    const cv::Matx23d m(cs, -sn, cd.x - (cs * cc.x - sn * cc.y), sn, cs,
                        cd.y - (sn * cc.x + cs * cc.y));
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
  std::sort(all.begin(), all.end(),
            [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  std::vector<Candidate> out;
  for (const Candidate& c : all) {
    if (static_cast<int>(out.size()) >= max_out) break;
    bool distinct = true;
    for (const Candidate& o : out)
      if (angleDiff(c.theta, o.theta) <= kSweepSameDeg * M_PI / 180. &&
          cv::norm(c.u - o.u) <= 3. * f) {
        distinct = false;
        break;
      }
    if (distinct) out.push_back(c);
  }
  return out;
}

SearchResult searchTransform(const MapScorer& scorer, const cv::Mat& ref_state,
                             const cv::Mat& mov_state, const EstimationParams& p,
                             const std::optional<Candidate>& extra, double distinct_cells,
                             double distinct_rad, const std::optional<Candidate>& probe) {
  SearchResult out;
  std::vector<Candidate> cands =
      rotationSweep(ref_state, mov_state, scorer.centroid(), p, p.refine_candidates);
  if (p.bnb_candidates > 0) {
    const std::vector<Candidate> bnb =
        branchAndBoundSweep(ref_state, mov_state, scorer.centroid(), p, p.bnb_candidates);
    cands.insert(cands.end(), bnb.begin(), bnb.end());
  }
  if (extra) cands.push_back(*extra);
  for (const auto& c : cands) out.refined.push_back(scorer.finish(c));
  if (probe) out.probe = scorer.finish(*probe);
  if (out.refined.empty()) return out;
  std::sort(out.refined.begin(), out.refined.end(),
            [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  const Candidate& best = out.refined.front();
  for (std::size_t i = 1; i < out.refined.size(); ++i) {
    const Candidate& c = out.refined[i];
    // A rival that puts walls across the other map's free space (more structural conflict cells
    // than the acceptance allows the best) is not another explanation of the two maps.
    const bool consistent =
        c.terms.structural_conflicts <= p.max_conflict_fraction * 0.5 * c.terms.wall_hits;
    if (consistent &&
        (angleDiff(c.theta, best.theta) > distinct_rad || cv::norm(c.u - best.u) > distinct_cells))
      out.second = std::max(out.second, c.score);
  }
  if (best.score > 0.) {
    out.jackknife = scorer.jackknife(best);
    out.fit = scorer.fitSpread(best);
    out.weakest = scorer.weakestConstraint(best);
  }
  return out;
}

}  // namespace tmrrt::octomap_merge::detail
