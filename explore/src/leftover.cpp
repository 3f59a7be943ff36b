#include "tmrrt/explore/leftover.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tmrrt/assigner/exploration_system.h"
#include "tmrrt/octomap_merge/map_merger.h"
#include "tmrrt/ompl_frontier/frontier_extraction.h"
#include "tmrrt/sim/simulation.h"

namespace tmrrt::explore {
namespace {

octomap_merge::Pose2D toMerge(const sim::Pose2D& p) {
  return {p.x, p.y, p.yaw};
}

/// The unobserved explorable cells of the world grid, in 8-connected regions (largest first).
std::vector<std::vector<int>> unobservedRegions(const sim::Simulation& sim) {
  const sim::CoverageTracker& cov = sim.coverage();
  const int w = sim.world().width(), h = sim.world().height();
  std::vector<std::uint8_t> open(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  for (std::size_t k = 0; k < cov.observableCells(); ++k)
    if (!cov.covered(k)) open[static_cast<std::size_t>(cov.cells()[k])] = 1;
  std::vector<std::vector<int>> regions;
  std::vector<int> stack;
  for (std::size_t start = 0; start < open.size(); ++start) {
    if (!open[start]) continue;
    regions.emplace_back();
    open[start] = 0;
    stack.assign(1, static_cast<int>(start));
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      regions.back().push_back(c);
      const int x = c % w, y = c / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const auto n = static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) + nx;
          if (!open[n]) continue;
          open[n] = 0;
          stack.push_back(static_cast<int>(n));
        }
    }
  }
  std::stable_sort(regions.begin(), regions.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return regions;
}

double nearest(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& q : points) best = std::min(best, (q - p).norm());
  return best;
}

}  // namespace

const char* toString(LeftoverReason r) {
  switch (r) {
    case LeftoverReason::NoFrontier:
      return "no_frontier";
    case LeftoverReason::Invalid:
      return "invalid";
    case LeftoverReason::NotDetected:
      return "not_detected";
    case LeftoverReason::NotAssigned:
      return "not_assigned";
  }
  return "?";
}

std::optional<octomap_merge::Pose2D> truthFromMerged(const sim::Simulation& sim,
                                                     const assigner::ExplorationSystem& system) {
  const octomap_merge::MergeResult& merge = system.mergeResult();
  const octomap_merge::MapMerger& merger = system.merger();
  for (std::size_t i = 0; i < merge.robots.size() && i < sim.robotCount(); ++i) {
    const auto source = merge.robots[i].source;
    const auto w = merger.worldFromMap(i);
    if (w && (source == octomap_merge::PoseSource::Known ||
              source == octomap_merge::PoseSource::Reference))
      return toMerge(sim.robot(i).start) * w->inverse();
  }
  return std::nullopt;
}

Leftover analyseLeftover(const sim::Simulation& sim, const assigner::ExplorationSystem& system) {
  Leftover out;
  const auto regions = unobservedRegions(sim);
  const map2d::Map2D& truth = sim.world().truth();
  const int w = sim.world().width();
  const octomap_merge::Pose2D merged_from_truth =
      truthFromMerged(sim, system).value_or(octomap_merge::Pose2D{}).inverse();
  // Frontier cells of the cleaned merged map, and the points the pipeline still held.
  std::vector<Eigen::Vector2d> frontier_cells;
  const map2d::Map2D& cleaned = system.cleanedMap();
  if (!cleaned.empty())
    for (const auto& cluster : ompl_frontier::extractFrontiers(cleaned))
      for (const auto& c : cluster.cells) frontier_cells.push_back(cleaned.cellToWorld(c));
  std::vector<Eigen::Vector2d> kept;
  for (const auto& f : system.frontiers()) kept.push_back(f.position);
  const auto& params = system.config().exploration;
  const double invalid_reach = params.invalid_distance + params.filter.bandwidth;
  for (const auto& region : regions) {
    out.cells += region.size();
    LeftoverRegion r;
    r.cells = region.size();
    // The frontier cell nearest to the region (its cells sampled, at most 400).
    const std::size_t stride = std::max<std::size_t>(1, region.size() / 400);
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d f(0., 0.);
    for (std::size_t k = 0; k < region.size(); ++k) {
      const Eigen::Vector2d p = truth.cellToWorld(region[k] % w, region[k] / w);
      r.centroid += p;
      if (k % stride) continue;
      const Eigen::Vector2d q = merged_from_truth.apply(p);
      for (const auto& c : frontier_cells) {
        const double d = (c - q).norm();
        if (d < best) best = d, f = c;
      }
    }
    r.centroid /= static_cast<double>(region.size());
    if (best > kFrontierReach)
      r.reason = LeftoverReason::NoFrontier;
    else if (nearest(system.invalidFrontiers(), f) <= invalid_reach)
      r.reason = LeftoverReason::Invalid;
    else if (nearest(kept, f) > kFrontierReach)
      r.reason = LeftoverReason::NotDetected;
    else
      r.reason = LeftoverReason::NotAssigned;
    out.cells_by_reason[static_cast<int>(r.reason)] += r.cells;
    if (out.regions.size() < Leftover::kMaxRegions) out.regions.push_back(r);
  }
  return out;
}

}  // namespace tmrrt::explore
