// map_merge_benchmark: timing of known-pose merging and cleanup on map_c (25 x 54 m at 0.05 m,
// three robot maps), and the accuracy of unknown-pose estimation over pairs of simulated robot
// maps with a range of overlaps. Prints one JSON object. Single-threaded OpenCV (one core).
//
//   build/bin/map_merge_benchmark [--maps-dir DIR] [--repeats N] [--pairs-per-bucket N]
//                                 [--seed S] [--feature orb|akaze|both] [--no-map-search]
//                                 [--min-margin M] [--free-weight W] [--conflict-weight W]
//                                 [--refine-candidates N] [--sweep-step DEG] [--scatter-weight W]
//                                 [--max-jackknife-deg D] [--bnb-candidates N]
//                                 [--bnb-cell-factor F] [--bnb-step DEG] [--distinct-m M]
//                                 [--distinct-deg DEG] [--verbose]
//                                 [--dump-dir DIR]
//                                 [--only I,J,...] [--pairs-cache DIR]
//
// The estimation figures include, at overlap >= 30 %, the causes of the failures (the refined
// candidates are compared with the truth: none near it, a wrong one scored higher, or the near
// one was refused) and how many pairs are ambiguous by construction (a candidate far from the
// truth scores >= (1 - min_margin) x the truth's score, so the margin rule refuses them even
// when the search is perfect). --verbose prints every pair to stderr, --dump-dir writes overlay
// PNGs of the failures, --only estimates just those pair numbers (debugging; figures partial).
// --pairs-cache DIR saves the generated pairs there, or loads them when DIR holds pairs of the same
// seed and pairs per bucket (generation takes minutes; for comparing estimator parameters).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "estimate_pairs.h"
#include "robot_view.h"
#include "tmrrt/cli/args.h"
#include "tmrrt/cli/output.h"
#include "tmrrt/map2d/map_io.h"
#include "tmrrt/octomap_merge/cleanup.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/octomap_merge/pose_estimation.h"
#include "tmrrt/octomap_merge/warp.h"

namespace om = tmrrt::octomap_merge;
namespace m2 = tmrrt::map2d;
namespace cli = tmrrt::cli;
using Clock = std::chrono::steady_clock;

namespace {

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double maxOf(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}
std::string num(double v, int prec = 3) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(prec);
  s << v;
  return s.str();
}
bool fileExists(const std::string& p) {
  return std::ifstream(p).good();
}

/// A synthetic 25 x 54 m corridors-and-rooms map at 0.05 m (used only when maps/map_c is absent).
m2::Map2D syntheticMapC() {
  m2::Map2D m(m2::GridInfo{500, 1080, 0.05, 0., 0.});
  cv::Mat img(1080, 500, CV_8U, cv::Scalar(om::kStateFree));
  cv::rectangle(img, {0, 0}, {499, 1079}, cv::Scalar(om::kStateOccupied), 3);
  cv::rectangle(img, {230, 0}, {270, 1079}, cv::Scalar(om::kStateFree), cv::FILLED);
  for (int y = 0; y < 1080; y += 120) {
    cv::line(img, {0, y}, {230, y}, cv::Scalar(om::kStateOccupied), 2);
    cv::line(img, {270, y}, {499, y}, cv::Scalar(om::kStateOccupied), 2);
  }
  cv::line(img, {230, 0}, {230, 1079}, cv::Scalar(om::kStateOccupied), 2);
  cv::line(img, {270, 0}, {270, 1079}, cv::Scalar(om::kStateOccupied), 2);
  for (int y = 60; y < 1080; y += 120) {
    cv::line(img, {230, y - 8}, {230, y + 8}, cv::Scalar(om::kStateFree), 3);
    cv::line(img, {270, y - 8}, {270, y + 8}, cv::Scalar(om::kStateFree), 3);
  }
  std::vector<std::int8_t> g;
  om::stateToOccupancy(img, g);
  m.assign(g);
  return m;
}

/// A robot map of the ground-truth cells whose world y lies in [y0, y1), in the robot's own frame.
m2::Map2D windowMap(const om::bench::GroundTruth& gt, double y0, double y1,
                    const om::Pose2D& pose) {
  cv::Mat vis(gt.state.size(), CV_8U, cv::Scalar(0));
  const int r0 = std::max(0, static_cast<int>((y0 - gt.grid.origin_y) / gt.grid.resolution));
  const int r1 =
      std::min(gt.grid.height, static_cast<int>((y1 - gt.grid.origin_y) / gt.grid.resolution));
  vis.rowRange(r0, r1).setTo(255);
  vis.setTo(0, gt.state == om::kStateUnknown);
  return om::bench::robotMap(gt, vis, pose, gt.grid.resolution);
}

/// Toggle one interior free cell of the map (bumps its revision; a realistic small update).
void touch(m2::Map2D& m, int k) {
  const int x = m.width() / 2 + (k % 7), y = m.height() / 2 + (k % 5);
  for (int dy = 0; dy < m.height() / 2; ++dy)
    for (int dx = 0; dx < 10; ++dx) {
      const int cx = x + dx, cy = (y + dy) % m.height();
      const m2::Cell c = m.get(cx, cy);
      if (c == m2::Cell::Free) {
        m.set(cx, cy, m2::Cell::Occupied);
        return;
      }
      if (c == m2::Cell::Occupied && k % 2) {
        m.set(cx, cy, m2::Cell::Free);
        return;
      }
    }
}

struct MergeFigures {
  double first_merge_ms{0}, merge_ms{0}, merge_cleanup_ms{0}, incremental_ms{0}, cleanup_ms{0},
      cleanup_map_ms{0};
  double agreement{0};
  std::size_t cleanup_removed{0};
  int cells{0};
};

MergeFigures mergeTiming(const om::bench::GroundTruth& gt, int repeats) {
  MergeFigures f;
  // Three robots covering the map in overlapping bands, each in its own frame (known poses).
  const double h = gt.grid.height * gt.grid.resolution, oy = gt.grid.origin_y;
  const std::vector<om::Pose2D> poses = {
      {1.0, 2.0, 0.0}, {24.0, 20.0, M_PI / 2}, {3.0, 50.0, -0.6}};
  const double bands[3][2] = {
      {oy, oy + 0.4 * h}, {oy + 0.3 * h, oy + 0.7 * h}, {oy + 0.6 * h, oy + h}};
  std::vector<std::shared_ptr<m2::Map2D>> maps;
  for (int i = 0; i < 3; ++i)
    maps.push_back(std::make_shared<m2::Map2D>(windowMap(gt, bands[i][0], bands[i][1], poses[i])));
  om::MergeParams p;
  p.world_bounds = gt.grid;
  p.cleanup.enabled = false;
  om::MapMerger merger(p);
  om::MergeParams pc = p;
  pc.cleanup.enabled = true;
  om::MapMerger merger_c(pc);
  for (int i = 0; i < 3; ++i) {
    merger.setRobot(i, maps[i], poses[i]);
    merger_c.setRobot(i, maps[i], poses[i]);
  }
  auto t0 = Clock::now();
  merger.merge(0.);
  f.first_merge_ms = ms(t0, Clock::now());
  merger_c.merge(0.);
  f.cells = gt.grid.width * gt.grid.height;
  // Agreement of the merged map with the ground truth on the ground truth's known cells.
  const cv::Mat ms_state = om::toStateImage(merger.map());
  const cv::Mat known = gt.state != om::kStateUnknown;
  f.agreement = static_cast<double>(cv::countNonZero((ms_state == gt.state) & known)) /
                cv::countNonZero(known);

  std::vector<double> all, all_c, one, clean, clean_map;
  for (int k = 0; k < repeats; ++k) {
    for (auto& m : maps) touch(*m, k);
    t0 = Clock::now();
    merger.merge(1. + k);
    all.push_back(ms(t0, Clock::now()));
    t0 = Clock::now();
    merger_c.merge(1. + k);
    all_c.push_back(ms(t0, Clock::now()));
    touch(*maps[1], k + 100);
    t0 = Clock::now();
    const auto& r = merger.merge(1.5 + k);
    one.push_back(ms(t0, Clock::now()));
    if (r.rewarped != 1) std::cerr << "warning: incremental merge re-warped " << r.rewarped << "\n";
  }
  // Cleanup as the merger runs it: morphology on the merged states, then assign into the cleaned
  // map (which already holds the previous cleaned result, so few cells touch the OcTree).
  m2::Map2D cleaned = om::cleanupMap(merger.map());
  std::vector<std::int8_t> buf;
  for (int k = 0; k < repeats; ++k) {
    t0 = Clock::now();
    cv::Mat st = om::toStateImage(merger.map());
    f.cleanup_removed = om::cleanupStateImage(st, om::CleanupParams{});
    om::stateToOccupancy(st, buf);
    cleaned.assign(buf);
    clean.push_back(ms(t0, Clock::now()));
  }
  for (int k = 0; k < std::max(3, repeats / 4); ++k) {
    t0 = Clock::now();
    const m2::Map2D c = om::cleanupMap(merger.map());
    clean_map.push_back(ms(t0, Clock::now()));
  }
  f.merge_ms = median(all);
  f.merge_cleanup_ms = median(all_c);
  f.incremental_ms = median(one);
  f.cleanup_ms = median(clean);
  f.cleanup_map_ms = median(clean_map);
  return f;
}

// --- pose estimation over simulated pairs
// ----------------------------------------------------------
using om::bench::Pair;

const std::vector<double> kBucketEdges = {0.1, 0.2, 0.3, 0.4, 0.5, 0.65, 0.8};

int bucketOf(double overlap) {
  for (std::size_t i = 0; i + 1 < kBucketEdges.size(); ++i)
    if (overlap >= kBucketEdges[i] && overlap < kBucketEdges[i + 1]) return static_cast<int>(i);
  return -1;
}

Eigen::Vector2d knownCentroid(const m2::Map2D& m) {
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  long n = 0;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x)
      if (m.cellUnchecked(x, y) != m2::Cell::Unknown) {
        s += m.cellToWorld(x, y);
        ++n;
      }
  return n ? Eigen::Vector2d(s / n) : s;
}

std::vector<Pair> makePairs(const om::bench::GroundTruth& gt, int per_bucket, std::mt19937& rng) {
  const int nb = static_cast<int>(kBucketEdges.size()) - 1;
  std::vector<int> count(nb, 0);
  std::vector<Pair> pairs;
  std::uniform_real_distribution<double> u01(0., 1.), uyaw(-M_PI, M_PI), ut(-20., 20.);
  std::normal_distribution<double> off(0., 3.0);
  const double clearance = 0.35, range = 4.0, step = 0.5;
  const int steps = 40, beams = 360;
  for (int attempt = 0; attempt < 60 * per_bucket * nb; ++attempt) {
    if (*std::min_element(count.begin(), count.end()) >= per_bucket) break;
    const Eigen::Vector2d sa = om::bench::randomFreePoint(gt, clearance, rng);
    const auto wa = om::bench::randomWalk(gt, sa, steps, step, clearance, rng);
    // B starts near a random point of A's walk; its distance controls the overlap.
    Eigen::Vector2d sb = wa[std::uniform_int_distribution<std::size_t>(0, wa.size() - 1)(rng)];
    const double spread = u01(rng) * 8.;
    bool found = false;
    for (int t = 0; t < 50 && !found; ++t) {
      const Eigen::Vector2d c = sb + spread * Eigen::Vector2d(off(rng), off(rng)) / 3.;
      const om::bench::GroundTruth& g = gt;
      const int cx = static_cast<int>(std::floor((c.x() - g.grid.origin_x) / g.grid.resolution));
      const int cy = static_cast<int>(std::floor((c.y() - g.grid.origin_y) / g.grid.resolution));
      if (cx >= 0 && cy >= 0 && cx < g.grid.width && cy < g.grid.height &&
          g.clearance.at<float>(cy, cx) >= clearance) {
        sb = c;
        found = true;
      }
    }
    if (!found) continue;
    const auto wb = om::bench::randomWalk(gt, sb, steps, step, clearance, rng);
    // Scans every 0.1 m along the walks, as a robot at 0.26 m/s with a 5 Hz LiDAR would take.
    const cv::Mat va = om::bench::visibleMask(gt, om::bench::densify(wa, 0.1), range, beams);
    const cv::Mat vb = om::bench::visibleMask(gt, om::bench::densify(wb, 0.1), range, beams);
    const double na = cv::countNonZero(va), nbv = cv::countNonZero(vb);
    if (na < 500 || nbv < 500) continue;
    const double overlap = cv::countNonZero(va & vb) / std::min(na, nbv);
    const int b = bucketOf(overlap);
    if (b < 0 || count[b] >= per_bucket) continue;
    ++count[b];
    const om::Pose2D gt_from_a{ut(rng), ut(rng), uyaw(rng)};
    const om::Pose2D gt_from_b{ut(rng), ut(rng), uyaw(rng)};
    Pair p;
    p.map = gt.name;
    p.overlap = overlap;
    p.a = om::bench::robotMap(gt, va, gt_from_a, gt.grid.resolution);
    p.b = om::bench::robotMap(gt, vb, gt_from_b, gt.grid.resolution);
    p.a_from_b = gt_from_a.inverse() * gt_from_b;
    p.b_centre = knownCentroid(p.b);
    pairs.push_back(std::move(p));
  }
  return pairs;
}

/// An overlay picture in A's frame: A walls black, A free grey, unknown white; B (placed at
/// `a_from_b`) walls red, B free tinted blue; A's frame is padded to contain B. Row 0 at the top
/// is the map's top row (the image is flipped vertically).
void dumpOverlay(const Pair& p, const om::Pose2D& a_from_b, const std::string& file) {
  const m2::GridInfo ga = p.a.info();
  const m2::GridInfo gb = p.b.info();
  // Grid covering both.
  m2::GridInfo g = ga;
  const cv::Rect rb = om::coveredRect(
      gb, a_from_b,
      m2::GridInfo{100000, 100000, ga.resolution, ga.origin_x - 5000 * ga.resolution,
                   ga.origin_y - 5000 * ga.resolution});
  const double x0 =
      std::min(ga.origin_x, ga.origin_x - 5000 * ga.resolution + rb.x * ga.resolution);
  const double y0 =
      std::min(ga.origin_y, ga.origin_y - 5000 * ga.resolution + rb.y * ga.resolution);
  const double x1 = std::max(ga.origin_x + ga.width * ga.resolution,
                             ga.origin_x + (rb.x + rb.width - 5000) * ga.resolution);
  const double y1 = std::max(ga.origin_y + ga.height * ga.resolution,
                             ga.origin_y + (rb.y + rb.height - 5000) * ga.resolution);
  g.origin_x = x0;
  g.origin_y = y0;
  g.width = static_cast<int>(std::ceil((x1 - x0) / g.resolution));
  g.height = static_cast<int>(std::ceil((y1 - y0) / g.resolution));
  const cv::Rect all(0, 0, g.width, g.height);
  const cv::Mat sa = om::warpToGrid(om::toStateImage(p.a), ga, om::Pose2D{}, g, all);
  const cv::Mat sb = om::warpToGrid(om::toStateImage(p.b), gb, a_from_b, g, all);
  cv::Mat img(sa.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  img.setTo(cv::Scalar(200, 200, 200), sa == om::kStateFree);
  cv::Mat bf = sb == om::kStateFree;
  img.setTo(cv::Scalar(255, 220, 170), bf & (sa != om::kStateFree));
  img.setTo(cv::Scalar(220, 170, 120), bf & (sa == om::kStateFree));
  img.setTo(cv::Scalar(0, 0, 0), sa == om::kStateOccupied);
  img.setTo(cv::Scalar(0, 0, 255), sb == om::kStateOccupied);
  img.setTo(cv::Scalar(0, 160, 0), (sb == om::kStateOccupied) & (sa == om::kStateOccupied));
  cv::flip(img, img, 0);
  const std::string tmp = tmrrt::cli::temporaryPath(file);
  if (!cv::imwrite(tmp, img)) {
    tmrrt::cli::discardFile(tmp);
    throw std::runtime_error("cannot write " + file);
  }
  tmrrt::cli::commitFile(tmp, file);
}

struct EstimateFigures {
  int pairs{0}, accepted{0}, success{0}, wrong{0}, pairs30{0}, success30{0};
  std::vector<double> err_m, err_deg, time_ms;
  std::vector<int> b_pairs, b_acc, b_succ, b_wrong;
  // Failures at overlap >= 30 % (not accepted, or accepted but wrong), by cause:
  int fail_no_candidate{0};  ///< no refined candidate within the success tolerance of the truth
  int fail_no_candidate_truth_wins{
      0};                 ///< ... and the truth, refined, outscores the best (search miss)
  int fail_outscored{0};  ///< a candidate near the truth, but a wrong one scored >= it
  int fail_refused{0};    ///< the best candidate is near the truth but was refused
  /// ... by which acceptance rule (the first words of the reason)
  std::map<std::string, int> refused_by;
  // Ambiguous by construction (overlap >= 30 %): a candidate farther than 0.5 m or 5 deg from the
  // truth scores at least (1 - min_margin) x the refined truth's score (the margin rule must then
  // refuse even a perfect search), or at least 0.9 x with no structural conflict ("equal").
  int ambiguous_margin{0}, ambiguous_equal{0};
  // Determinable (overlap >= 30 %): the truth, refined by the search's own refinement, lands
  // within the success tolerance, and no candidate farther than 0.5 m or 5 deg from the truth
  // scores >= 0.9 x the refined truth without structural conflicts (a rival that explains both
  // maps as well as the truth).
  int determinable30{0}, success_determinable30{0};
};

EstimateFigures evaluate(const std::vector<Pair>& pairs, const om::EstimationParams& ep,
                         bool verbose, const std::string& dump_dir, const std::vector<int>& only) {
  EstimateFigures f;
  const int nb = static_cast<int>(kBucketEdges.size()) - 1;
  f.b_pairs.assign(nb, 0);
  f.b_acc = f.b_succ = f.b_wrong = f.b_pairs;
  for (std::size_t index = 0; index < pairs.size(); ++index) {
    const Pair& p = pairs[index];
    if (!only.empty() &&
        std::find(only.begin(), only.end(), static_cast<int>(index)) == only.end()) {
      ++f.pairs;  // keeps the pair numbers of the full run
      continue;
    }
    const auto t0 = Clock::now();
    const om::TransformEstimate e = om::estimateTransform(p.a, p.b, ep);
    f.time_ms.push_back(ms(t0, Clock::now()));
    // Diagnosis (not timed): the same estimation with the candidates and the truth as a probe.
    om::EstimateDiagnostics diag;
    diag.probe = p.a_from_b;
    if (ep.map_search) om::estimateTransform(p.a, p.b, ep, &diag);
    auto near = [&p](const om::Pose2D& t) {
      const double dm = (t.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm();
      const double dd = std::abs(om::Pose2D::wrapAngle(t.yaw - p.a_from_b.yaw)) * 180. / M_PI;
      return dm <= 0.2 && dd <= 2.0;
    };
    const int b = bucketOf(p.overlap);
    ++f.pairs;
    ++f.b_pairs[b];
    const bool big = p.overlap >= 0.3;
    f.pairs30 += big;
    const double em =
        (e.reference_from_moving.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm();
    const double ed =
        std::abs(om::Pose2D::wrapAngle(e.reference_from_moving.yaw - p.a_from_b.yaw)) * 180. / M_PI;
    if (verbose)
      std::cerr << "pair " << f.pairs - 1 << " " << p.map << " overlap " << num(p.overlap, 2)
                << " acc " << e.accepted << " err " << num(em, 3) << " m " << num(ed, 2)
                << " deg inl " << e.quality.inliers << "/" << e.quality.matches << " conf "
                << num(e.quality.confidence, 2) << " agr " << num(e.quality.agreement, 3) << " ov "
                << e.quality.overlap_cells << " hits " << e.quality.wall_hits << " sec "
                << e.quality.second_inliers << " score " << num(e.quality.score, 0) << "/"
                << num(e.quality.second_score, 0) << " feat " << e.quality.from_features << " ovf "
                << num(e.quality.overlap_fraction, 2) << " sc " << e.quality.structural_conflicts
                << " jk " << num(e.quality.jackknife_deg, 2) << " " << num(e.quality.jackknife_m, 3)
                << " far " << num(e.quality.jackknife_far_m, 3) << " weak "
                << num(e.quality.weakest_walls, 1) << " ls " << num(e.quality.fit_sd_deg, 3) << " "
                << num(e.quality.fit_sd_m, 4) << " " << e.reason << "\n";
    bool determinable = false;
    if (big && ep.map_search && diag.probe_result && diag.probe_result->score > 0.) {
      const double st = diag.probe_result->score;
      determinable = near(diag.probe_result->reference_from_moving);
      for (const auto& c : diag.candidates) {
        const double dm =
            (c.reference_from_moving.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm();
        const double dd =
            std::abs(om::Pose2D::wrapAngle(c.reference_from_moving.yaw - p.a_from_b.yaw));
        if ((dm > 0.5 || dd > 5. * M_PI / 180.) && c.score >= 0.9 * st &&
            c.structural_conflicts == 0)
          determinable = false;
      }
      for (const auto& c : diag.candidates) {
        const double dm =
            (c.reference_from_moving.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm();
        const double dd =
            std::abs(om::Pose2D::wrapAngle(c.reference_from_moving.yaw - p.a_from_b.yaw));
        if (dm <= 0.5 && dd <= 5. * M_PI / 180.) continue;
        const bool am = c.score >= (1. - ep.min_margin) * st;
        const bool ae = c.score >= 0.9 * st && c.structural_conflicts == 0;
        f.ambiguous_margin += am;
        f.ambiguous_equal += ae;
        if (verbose && am) std::cerr << "  ambiguous" << (ae ? " (equal)" : "") << "\n";
        break;  // candidates are sorted by score: the first far one is the strongest rival
      }
    }
    if (verbose && diag.probe_result) {
      const auto& t = diag.probe_result->reference_from_moving;
      std::cerr << "  truth refined to "
                << num((t.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm(), 3) << " m "
                << num(om::Pose2D::wrapAngle(t.yaw - p.a_from_b.yaw) * 180. / M_PI, 2) << " deg\n";
    }
    const bool ok = e.accepted && em <= 0.2 && ed <= 2.0;
    f.determinable30 += determinable;
    f.success_determinable30 += determinable && ok;
    if (verbose && big) std::cerr << "  determinable " << determinable << "\n";
    // Failures at >= 30 % and wrong accepts are explained; with --only, every failure.
    if ((big || e.accepted || !only.empty()) && !ok && ep.map_search) {
      std::string cause;
      if (!diag.candidates.empty() && near(diag.candidates.front().reference_from_moving)) {
        f.fail_refused += big;
        if (big) {
          const std::string r = e.reason;
          const std::size_t cut = std::min(r.find(':'), r.find_first_of("0123456789"));
          std::string rule = r.substr(0, cut);
          while (!rule.empty() && rule.back() == ' ') rule.pop_back();
          ++f.refused_by[rule];
        }
        cause = "refused";
      } else {
        bool any = false;
        for (const auto& c : diag.candidates) any = any || near(c.reference_from_moving);
        if (any) {
          f.fail_outscored += big;
          cause = "outscored";
        } else {
          f.fail_no_candidate += big;
          cause = "no_candidate";
          if (diag.probe_result && !diag.candidates.empty() &&
              diag.probe_result->score > diag.candidates.front().score) {
            f.fail_no_candidate_truth_wins += big;
            cause += "(truth wins)";
          }
        }
      }
      if (!dump_dir.empty()) {
        const std::string stem = dump_dir + "/pair" + std::to_string(f.pairs - 1) + "_" + p.map;
        dumpOverlay(p, p.a_from_b, stem + "_truth.png");
        if (!diag.candidates.empty())
          dumpOverlay(p, diag.candidates.front().reference_from_moving, stem + "_best.png");
        for (const auto& c : diag.candidates)  // the best candidate that is not near the truth
          if (!near(c.reference_from_moving)) {
            dumpOverlay(p, c.reference_from_moving, stem + "_rival.png");
            break;
          }
      }
      if (verbose) {
        auto terms = [](const om::EstimateDiagnostics::Scored& c) {
          return "ov " + std::to_string(c.overlap) + " fa " + std::to_string(c.free_agree) +
                 " wh " + std::to_string(c.wall_hits) + " wc " + std::to_string(c.wall_conflicts) +
                 " sc " + std::to_string(c.structural_conflicts);
        };
        if (diag.probe_result) {
          const auto& t = diag.probe_result->reference_from_moving;
          std::cerr << "  truth " << terms(*diag.probe_result) << " refined to "
                    << num((t.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm(), 3) << " m "
                    << num(om::Pose2D::wrapAngle(t.yaw - p.a_from_b.yaw) * 180. / M_PI, 2)
                    << " deg\n";
        }
        for (const auto& c : diag.candidates)
          if (!near(c.reference_from_moving)) {
            std::cerr << "  rival " << num(c.score, 1) << " " << terms(c) << "\n";
            break;
          }
        std::cerr << "  cause " << cause << " truth_score "
                  << (diag.probe_result ? num(diag.probe_result->score, 1) : "-") << " cands";
        for (std::size_t i = 0; i < std::min<std::size_t>(5, diag.candidates.size()); ++i) {
          const auto& c = diag.candidates[i];
          const double dm =
              (c.reference_from_moving.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm();
          const double dd =
              om::Pose2D::wrapAngle(c.reference_from_moving.yaw - p.a_from_b.yaw) * 180. / M_PI;
          std::cerr << " [" << num(c.score, 1) << " " << num(dm, 2) << "m " << num(dd, 1) << "d]";
        }
        std::cerr << "\n";
        // The candidate closest to the truth (search diagnostics: did the sweep come near it?).
        double best_d = 1e9;
        const om::EstimateDiagnostics::Scored* closest = nullptr;
        for (const auto& c : diag.candidates) {
          const double dm =
              (c.reference_from_moving.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm();
          const double dd =
              std::abs(om::Pose2D::wrapAngle(c.reference_from_moving.yaw - p.a_from_b.yaw)) * 180. /
              M_PI;
          if (dm + 0.1 * dd < best_d) {
            best_d = dm + 0.1 * dd;
            closest = &c;
          }
        }
        if (closest) {
          const auto& t = closest->reference_from_moving;
          std::cerr << "  closest candidate "
                    << num((t.apply(p.b_centre) - p.a_from_b.apply(p.b_centre)).norm(), 2) << " m "
                    << num(om::Pose2D::wrapAngle(t.yaw - p.a_from_b.yaw) * 180. / M_PI, 1)
                    << " deg score " << num(closest->score, 1) << " of " << diag.candidates.size()
                    << "\n";
        }
      }
    }
    if (!e.accepted) continue;
    ++f.accepted;
    ++f.b_acc[b];
    f.err_m.push_back(em);
    f.err_deg.push_back(ed);
    if (em <= 0.2 && ed <= 2.0) {
      ++f.success;
      ++f.b_succ[b];
      f.success30 += big;
    } else {
      ++f.wrong;
      ++f.b_wrong[b];
    }
  }
  return f;
}

std::string estimateJson(const EstimateFigures& f, const std::string& indent) {
  std::ostringstream o;
  o << indent << "\"pairs\": " << f.pairs << ",\n"
    << indent << "\"pairs_overlap_ge_30\": " << f.pairs30 << ",\n"
    << indent << "\"estimate_success_rate\": "
    << num(f.pairs30 ? static_cast<double>(f.success30) / f.pairs30 : NAN, 3) << ",\n"
    << indent << "\"estimate_success_rate_all\": "
    << num(f.pairs ? static_cast<double>(f.success) / f.pairs : NAN, 3) << ",\n"
    << indent << "\"accepted\": " << f.accepted << ",\n"
    << indent << "\"accepted_but_wrong\": " << f.wrong << ",\n"
    << indent << "\"estimate_error_m\": " << num(median(f.err_m), 3) << ",\n"
    << indent << "\"estimate_error_m_max\": " << num(maxOf(f.err_m), 3) << ",\n"
    << indent << "\"estimate_error_deg\": " << num(median(f.err_deg), 3) << ",\n"
    << indent << "\"estimate_error_deg_max\": " << num(maxOf(f.err_deg), 3) << ",\n"
    << indent << "\"estimate_ms\": " << num(median(f.time_ms), 2) << ",\n"
    << indent << "\"failures_overlap_ge_30\": {\"no_candidate\": " << f.fail_no_candidate
    << ", \"no_candidate_truth_scores_higher\": " << f.fail_no_candidate_truth_wins
    << ", \"outscored\": " << f.fail_outscored << ", \"refused\": " << f.fail_refused << "},\n";
  o << indent << "\"refused_by_rule_overlap_ge_30\": {";
  for (auto it = f.refused_by.begin(); it != f.refused_by.end(); ++it)
    o << (it == f.refused_by.begin() ? "" : ", ") << "\"" << it->first << "\": " << it->second;
  o << "},\n"
    << indent << "\"ambiguous_overlap_ge_30\": {\"margin\": " << f.ambiguous_margin
    << ", \"equal\": " << f.ambiguous_equal << "},\n"
    << indent << "\"pairs_determinable_overlap_ge_30\": " << f.determinable30 << ",\n"
    << indent << "\"estimate_success_rate_determinable\": "
    << num(f.determinable30 ? static_cast<double>(f.success_determinable30) / f.determinable30
                            : NAN,
           3)
    << ",\n"
    << indent
    << "\"determinable_definition\": \"overlap >= 30 % and the truth, refined by the "
       "estimator's own local refinement, within 0.2 m and 2 deg of the truth, and no candidate "
       "farther than 0.5 m or 5 deg from the truth scoring >= 0.9 x the refined truth without "
       "structural conflicts\",\n"
    << indent << "\"success_rate_cap\": "
    << num(f.pairs30 ? 1. - static_cast<double>(f.ambiguous_margin) / f.pairs30 : NAN, 3) << ",\n"
    << indent << "\"overlap_buckets\": [";
  for (std::size_t b = 0; b + 1 < kBucketEdges.size(); ++b)
    o << (b ? ", " : "") << "{\"overlap\": [" << num(kBucketEdges[b], 2) << ", "
      << num(kBucketEdges[b + 1], 2) << "], \"pairs\": " << f.b_pairs[b]
      << ", \"accepted\": " << f.b_acc[b] << ", \"success\": " << f.b_succ[b]
      << ", \"wrong\": " << f.b_wrong[b] << "}";
  o << "]";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string maps_dir = std::string(TMRRT_SOURCE_DIR) + "/maps";
  int repeats = 21, per_bucket = 6, seed_arg = 7;
  std::string feature = "both";
  bool verbose = false, map_search = true, no_map_search = false;
  std::string dump_dir, pairs_cache;
  std::vector<int> only;  // debugging: estimate only these pair numbers (figures then partial)
  om::EstimationParams ep;
  std::string only_list;
  cli::ArgParser args("map_merge_benchmark",
                      "merge / cleanup timing on map_c and pose-estimation accuracy; prints JSON");
  args.text("--maps-dir", maps_dir, "DIR",
            "where map_c, map_b and willow-full are (default maps/)");
  args.integer("--repeats", repeats, 1, 100000, "timing repeats (default 21)");
  args.integer("--pairs-per-bucket", per_bucket, 1, 10000, "pairs per overlap bucket (default 6)");
  args.integer("--seed", seed_arg, 0, 2147483647, "seed of the pairs (default 7)");
  args.choice("--feature", feature, {"orb", "akaze", "both"}, "feature detector (default both)");
  args.flag("--verbose", verbose, "every pair on stderr");
  args.text("--dump-dir", dump_dir, "DIR", "overlay PNGs of the failures (>= 30 % overlap)");
  args.text("--pairs-cache", pairs_cache, "DIR", "save / load the generated pairs");
  args.flag("--no-map-search", no_map_search, "the feature-only estimator");
  args.text("--only", only_list, "I,J,...", "estimate only these pair numbers (debugging)");
  args.real("--free-weight", ep.free_weight, 0., 1e6, "estimation.free_weight");
  args.real("--conflict-weight", ep.conflict_weight, 0., 1e6, "estimation.conflict_weight");
  args.real("--min-margin", ep.min_margin, 0., 1., "estimation.min_margin");
  args.integer("--refine-candidates", ep.refine_candidates, 2, 100000,
               "estimation.refine_candidates");
  args.real("--sweep-step", ep.sweep_step_deg, 1e-3, 90., "estimation.sweep_step_deg [deg]");
  args.integer("--bnb-candidates", ep.bnb_candidates, 0, 256, "estimation.bnb_candidates");
  args.integer("--bnb-cell-factor", ep.bnb_cell_factor, 1, 8, "estimation.bnb_cell_factor");
  args.real("--bnb-step", ep.bnb_step_deg, 1e-3, 90., "estimation.bnb_step_deg [deg]");
  args.real("--distinct-m", ep.distinct_m, 0., 1e3, "estimation.distinct_m [m]");
  args.real("--distinct-deg", ep.distinct_deg, 0., 180., "estimation.distinct_deg [deg]");
  args.real("--scatter-weight", ep.scatter_weight, 0., 100., "estimation.scatter_weight");
  args.real("--max-jackknife-deg", ep.max_jackknife_deg, 0., 180.,
            "estimation.max_jackknife_deg [deg]");
  if (const auto code = args.parseCommandLine(argc, argv)) return *code;
  try {
    std::stringstream ss(only_list);
    for (std::string t; std::getline(ss, t, ',');)
      only.push_back(static_cast<int>(cli::parseWhole("--only", t, 0, 1000000)));
    ep.validate();
  } catch (const std::exception& e) {
    std::cerr << "map_merge_benchmark: " << e.what() << "\n" << args.usage();
    return 2;
  }
  const auto seed = static_cast<unsigned>(seed_arg);
  map_search = !no_map_search;
  cv::setNumThreads(1);
  try {
    const bool have_c = fileExists(maps_dir + "/map_c.yaml");
    const m2::Map2D map_c = have_c ? m2::loadMap(maps_dir + "/map_c.yaml") : syntheticMapC();
    const om::bench::GroundTruth gt_c = om::bench::makeGroundTruth("map_c", map_c);
    const MergeFigures mf = mergeTiming(gt_c, repeats);

    std::vector<om::bench::GroundTruth> gts;
    for (const std::string name : {"willow-full", "map_b", "map_c"}) {
      const std::string path = maps_dir + "/" + name + ".yaml";
      if (name == std::string("map_c"))
        gts.push_back(gt_c);
      else if (fileExists(path))
        gts.push_back(om::bench::makeGroundTruth(name, m2::loadMap(path)));
    }
    std::string names;
    for (const auto& gt : gts) names += (names.empty() ? "\"" : ", \"") + gt.name + "\"";
    const std::string cache_key = "seed " + std::to_string(seed) + " pairs_per_bucket " +
                                  std::to_string(per_bucket) + " maps " + names;
    std::vector<Pair> pairs;
    if (pairs_cache.empty() || !om::bench::loadPairs(pairs_cache, cache_key, pairs)) {
      std::mt19937 rng(seed);
      for (const auto& gt : gts) {
        auto p = makePairs(gt, per_bucket, rng);
        for (auto& x : p) pairs.push_back(std::move(x));
      }
      if (!pairs_cache.empty()) om::bench::savePairs(pairs_cache, cache_key, pairs);
    }

    std::cout << "{\n"
              << "  \"merge_map\": \"" << (have_c ? "maps/map_c.yaml" : "synthetic 25x54 m")
              << "\",\n"
              << "  \"merge_cells\": " << mf.cells << ",\n"
              << "  \"robots\": 3,\n"
              << "  \"opencv_threads\": " << cv::getNumThreads() << ",\n"
              << "  \"repeats\": " << repeats << ",\n"
              << "  \"first_merge_ms\": " << num(mf.first_merge_ms, 2) << ",\n"
              << "  \"merge_ms\": " << num(mf.merge_ms, 2) << ",\n"
              << "  \"incremental_merge_ms\": " << num(mf.incremental_ms, 2) << ",\n"
              << "  \"cleanup_ms\": " << num(mf.cleanup_ms, 2) << ",\n"
              << "  \"merge_plus_cleanup_ms\": " << num(mf.merge_cleanup_ms, 2) << ",\n"
              << "  \"cleanup_map_copy_ms\": " << num(mf.cleanup_map_ms, 2) << ",\n"
              << "  \"cleanup_removed_cells\": " << mf.cleanup_removed << ",\n"
              << "  \"merged_vs_ground_truth_agreement\": " << num(mf.agreement, 4) << ",\n"
              << "  \"estimate_maps\": [" << names << "],\n"
              << "  \"overlap_definition\": \"|A and B seen cells| / min(|A|, |B|)\",\n"
              << "  \"success_criterion\": \"accepted and error <= 0.2 m (at the moving map's "
                 "centroid) and <= 2 deg\",\n";
    const bool orb = feature != "akaze", akaze = feature != "orb";
    ep.map_search = map_search;
    ep.validate();
    std::cout << "  \"map_search\": " << (map_search ? "true" : "false") << ",\n";
    if (orb) {
      const EstimateFigures f = evaluate(pairs, ep, verbose, dump_dir, only);
      std::cout << "  \"feature\": \"orb\",\n" << estimateJson(f, "  ") << (akaze ? ",\n" : "\n");
    }
    if (akaze) {
      ep.feature = om::FeatureType::Akaze;
      const EstimateFigures f = evaluate(pairs, ep, verbose, dump_dir, only);
      std::cout << "  \"akaze\": {\n" << estimateJson(f, "    ") << "\n  }\n";
    }
    std::cout << "}\n";
  } catch (const std::exception& e) {
    std::cerr << "map_merge_benchmark: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
