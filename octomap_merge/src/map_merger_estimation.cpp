// MapMerger: estimating the transforms of the robots without a known initial pose (in merge(),
// or one attempt at a time on a worker thread with EstimationParams::background).
#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <vector>

#include "merger_slot.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/octomap_merge/pose_estimation.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {

std::optional<MapMerger::Evidence> MapMerger::attemptDue(
    std::size_t i, double time_s, std::vector<std::optional<std::size_t>>& known) const {
  auto knownOf = [&](std::size_t j) {
    if (!known[j]) known[j] = slots_[j].knownCells();
    return *known[j];
  };
  const Slot& s = slots_[i];
  if (!s.set || s.input.init_pose || s.source == PoseSource::Reference) return std::nullopt;
  Evidence ev;
  ev.own = knownOf(i);
  if (ev.own == 0) return std::nullopt;
  // The reference: every other robot already in the merge.
  bool any_other = false;
  for (std::size_t j = 0; j < slots_.size(); ++j)
    if (j != i && slots_[j].in_merge && !slots_[j].roi.empty()) {
      any_other = true;
      ev.reference_known += knownOf(j);
    }
  if (!any_other) return std::nullopt;  // nothing to match against yet (not an attempt)
  if (s.attempts == 0) return ev;
  const EstimationParams& ep = params_.estimation;
  if (time_s - s.last_attempt_time < ep.period_s) return std::nullopt;
  const bool changed = s.attempt_map_ptr != s.input.map.get() ||
                       s.attempt_map_rev != s.input.map->revision() ||
                       s.attempt_anchor_version != anchored_version_;
  if (!changed) return std::nullopt;
  // New evidence: either side grew by regrow_fraction (0: any change is enough).
  const double grow = 1. + ep.regrow_fraction;
  const bool grown = ep.regrow_fraction <= 0. ||
                     static_cast<double>(ev.own) >= grow * static_cast<double>(s.attempt_known) ||
                     static_cast<double>(ev.reference_known) >=
                         grow * static_cast<double>(s.attempt_reference_known);
  if (!grown) return std::nullopt;
  return ev;
}

void MapMerger::startAttempt(Slot& s, double time_s, const Evidence& ev) {
  s.last_attempt_time = time_s;
  s.attempt_map_ptr = s.input.map.get();
  s.attempt_map_rev = s.input.map->revision();
  s.attempt_anchor_version = anchored_version_;
  s.attempt_known = ev.own;
  s.attempt_reference_known = ev.reference_known;
}

MapMerger::Attempt MapMerger::runAttempt(const cv::Mat& reference,
                                         const map2d::GridInfo& reference_grid,
                                         const cv::Mat& moving, const map2d::GridInfo& moving_grid,
                                         const EstimationParams& params,
                                         const std::optional<Pose2D>& kept) {
  Attempt out;
  EstimateDiagnostics diag;
  diag.probe = kept;
  out.estimate = estimateTransform(reference, reference_grid, moving, moving_grid, params,
                                   kept ? &diag : nullptr);
  if (diag.probe_result) out.kept_score = diag.probe_result->score;
  return out;
}

void MapMerger::finishAttempt(std::size_t i, const Attempt& attempt) {
  Slot& s = slots_[i];
  const TransformEstimate& est = attempt.estimate;
  ++s.attempts;
  s.best_confidence = std::max(s.best_confidence, est.quality.confidence);
  s.last_attempt = est;
  if (!est.accepted) return;
  if (s.estimate && s.accepted && s.input.map) {
    // Where the two transforms put the middle of the robot's map, and how they are turned.
    const map2d::Map2D& m = *s.input.map;
    const Eigen::Vector2d mid = m.cellToWorld(m.width() / 2, m.height() / 2);
    const EstimationParams& ep = params_.estimation;
    const bool elsewhere =
        (est.reference_from_moving.apply(mid) - s.estimate->apply(mid)).norm() > ep.distinct_m ||
        std::abs(Pose2D::wrapAngle(est.reference_from_moving.yaw - s.estimate->yaw)) >
            ep.distinct_deg * M_PI / 180.;
    // A placement elsewhere must explain the maps as they are now better than the kept one (a
    // small map accepted along a repeated corridor, corrected once the maps grew).
    const bool better = attempt.kept_score ? est.quality.score > *attempt.kept_score
                                           : est.quality.confidence >= s.accepted->confidence;
    if (elsewhere && !better) return;
  }
  s.estimate = est.reference_from_moving;
  s.accepted = est.quality;
  s.pose = s.estimate;
  s.source = PoseSource::Estimated;
  // Place it now so that the robots after it can match against it in this same merge.
  s.in_merge = true;
  const bool grew = updateGrid();
  bool changed_any = false;
  for (Slot& o : slots_) {
    if (o.in_merge && refreshLayer(o, grew) != Refresh::None) {
      o.rewarped = true;
      changed_any = true;
    }
  }
  if (changed_any) ++anchored_version_;
  s.attempt_anchor_version = anchored_version_;  // its own placement is no news to itself
}

void MapMerger::estimatePending(double time_s) {
  if (params_.estimation.background) {
    estimateInBackground(time_s);
    return;
  }
  std::vector<std::optional<std::size_t>> known(slots_.size());
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const std::optional<Evidence> ev = attemptDue(i, time_s, known);
    if (!ev) continue;
    Slot& s = slots_[i];
    cv::Mat others;
    compose(others, i);
    const map2d::Map2D& m = *s.input.map;
    startAttempt(s, time_s, *ev);
    finishAttempt(
        i, runAttempt(others, grid_, toStateImage(m), m.info(), params_.estimation, s.estimate));
  }
}

void MapMerger::estimateInBackground(double time_s) {
  if (job_) {
    if (job_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    Job done = std::move(*job_);
    job_.reset();
    const Attempt attempt = done.result.get();
    const Slot& s = slots_[done.robot];
    // Applies only to the frames it was made in (not reset, same world, pose still unknown).
    if (s.set && !s.input.init_pose && s.source != PoseSource::Reference &&
        s.generation == done.generation && world_version_ == done.world_version)
      finishAttempt(done.robot, attempt);
  }
  std::vector<std::optional<std::size_t>> known(slots_.size());
  const std::size_t n = slots_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (next_job_robot_ + k) % n;
    const std::optional<Evidence> ev = attemptDue(i, time_s, known);
    if (!ev) continue;
    Slot& s = slots_[i];
    // Copies: the worker reads nothing the merger or the caller may change meanwhile.
    cv::Mat others;
    compose(others, i);
    cv::Mat moving = toStateImage(*s.input.map);
    startAttempt(s, time_s, *ev);
    Job job;
    job.robot = i;
    job.generation = s.generation;
    job.world_version = world_version_;
    job.result = std::async(
        std::launch::async,
        [others, grid = grid_, moving, info = s.input.map->info(), ep = params_.estimation,
         kept = s.estimate]() { return runAttempt(others, grid, moving, info, ep, kept); });
    job_ = std::move(job);
    next_job_robot_ = (i + 1) % n;
    return;
  }
}

}  // namespace tmrrt::octomap_merge
