#include "tmrrt/sim/frontier_explorer.h"

#include <cmath>

namespace tmrrt::sim {

using assigner::GoalStatus;
using assigner::Pose2D;
using map2d::Cell;

namespace {
Pose2D composeP(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.yaw + b.yaw};
}
Pose2D inverseP(const Pose2D& a) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {-(c * a.x + s * a.y), -(-s * a.x + c * a.y), -a.yaw};
}
}  // namespace

NearestFrontierExplorer::NearestFrontierExplorer(assigner::RobotInterface& robots,
                                                 FrontierExplorerParams params)
    : robots_(robots), params_(params), state_(robots.robotCount()) {}

bool NearestFrontierExplorer::isFrontier(const map2d::Map2D& m, int x, int y) const {
  if (m.get(x, y) != Cell::Free) return false;
  // A free cell with at least `min_unknown_neighbours` unknown cells among its 8 neighbours, so
  // that one-cell gaps in a mapped wall (grazing beams) do not count.
  int unknown = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      unknown += (dx || dy) && m.get(x + dx, y + dy) == Cell::Unknown;
  return unknown >= params_.min_unknown_neighbours;
}

bool NearestFrontierExplorer::pick(std::size_t i, const map2d::Map2D& m, const Pose2D& pose,
                                   Pose2D& goal) {
  const auto start = m.worldToCell(pose.x, pose.y);
  if (!start) return false;
  const int w = m.width(), h = m.height();
  if (seen_.size() != static_cast<std::size_t>(w) * h) {
    seen_.assign(static_cast<std::size_t>(w) * h, 0);
    generation_ = 0;
  }
  ++generation_;
  // Other robots' goals in this robot's frame.
  std::vector<Pose2D> others;
  const auto init_i = robots_.initialPose(i);
  for (std::size_t j = 0; j < state_.size(); ++j) {
    if (j == i || !state_[j].has_goal) continue;
    const auto init_j = robots_.initialPose(j);
    if (!init_i || !init_j) continue;
    others.push_back(composeP(inverseP(*init_i), composeP(*init_j, state_[j].goal)));
  }
  const double res = m.resolution();
  const int cr = static_cast<int>(std::ceil(params_.clearance / res));
  auto acceptable = [&](int x, int y) {
    const auto c = m.cellToWorld(x, y);
    if (std::hypot(c.x() - pose.x, c.y() - pose.y) < params_.min_goal_distance) return false;
    for (const auto& b : state_[i].blacklist)
      if (std::hypot(c.x() - b.x, c.y() - b.y) < params_.blacklist_radius) return false;
    for (const auto& o : others)
      if (std::hypot(c.x() - o.x, c.y() - o.y) < params_.separation) return false;
    for (int dy = -cr; dy <= cr; ++dy)
      for (int dx = -cr; dx <= cr; ++dx)
        if (dx * dx + dy * dy <= cr * cr && m.get(x + dx, y + dy) == Cell::Occupied) return false;
    return true;
  };
  queue_.clear();
  const int s = start->y * w + start->x;
  queue_.push_back({s, start->x, start->y});
  seen_[static_cast<std::size_t>(s)] = generation_;
  // The BFS reads the raster directly; isFrontier's test, without bounds checks off the border.
  const std::int8_t* const r = m.raster().data();
  constexpr auto kFree = static_cast<std::int8_t>(Cell::Free),
                 kUnknown = static_cast<std::int8_t>(Cell::Unknown);
  auto frontier = [&](int x, int y, int i) {
    if (x < 1 || y < 1 || x >= w - 1 || y >= h - 1) return isFrontier(m, x, y);
    int unknown = (r[i - w - 1] == kUnknown) + (r[i - w] == kUnknown) + (r[i - w + 1] == kUnknown) +
                  (r[i - 1] == kUnknown) + (r[i + 1] == kUnknown) + (r[i + w - 1] == kUnknown) +
                  (r[i + w] == kUnknown) + (r[i + w + 1] == kUnknown);
    return unknown >= params_.min_unknown_neighbours;
  };
  static constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
  std::uint32_t* const seen = seen_.data();
  for (std::size_t k = 0; k < queue_.size(); ++k) {
    const auto [i, x, y] = queue_[k];
    // Every queued cell is free (the start only if it is: isFrontier checks it).
    if ((k > 0 || r[i] == kFree) && frontier(x, y, i) && acceptable(x, y)) {
      const auto c = m.cellToWorld(x, y);
      goal = {c.x(), c.y(), std::atan2(c.y() - pose.y, c.x() - pose.x)};
      return true;
    }
    for (int d = 0; d < 4; ++d) {
      const int nx = x + kDx[d], ny = y + kDy[d];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int ni = ny * w + nx;
      if (seen[ni] == generation_ || r[ni] != kFree) continue;
      seen[ni] = generation_;
      queue_.push_back({ni, nx, ny});
    }
  }
  return false;
}

void NearestFrontierExplorer::update() {
  const double now = robots_.now();
  bool all_exhausted = true;
  for (std::size_t i = 0; i < state_.size(); ++i) {
    auto& st = state_[i];
    const GoalStatus status = robots_.goalStatus(i).status;
    const bool changed = status != st.last_status;
    st.last_status = status;
    if (!changed && now < st.next_check) {
      all_exhausted = all_exhausted && st.exhausted;
      continue;
    }
    st.next_check = now + params_.period;
    const auto snap = robots_.map(i);
    const auto pose = robots_.pose(i);
    if (!snap.map || !pose) {
      all_exhausted = false;
      continue;
    }
    if (st.has_goal && (status == GoalStatus::Aborted || status == GoalStatus::Rejected))
      st.blacklist.push_back(st.goal);
    bool need = !assigner::isBusy(status);
    if (!need && st.has_goal) {
      const auto c = snap.map->worldToCell(st.goal.x, st.goal.y);
      need = !c || !isFrontier(*snap.map, c->x, c->y);
    }
    if (need) {
      Pose2D g;
      if (pick(i, *snap.map, pose->pose, g)) {
        st.goal = g;
        st.has_goal = true;
        st.exhausted = false;
        robots_.sendGoal(i, g);
        st.last_status = robots_.goalStatus(i).status;
      } else {
        st.exhausted = true;
        if (st.has_goal && assigner::isBusy(status)) robots_.cancelGoal(i);
        st.has_goal = false;
        st.last_status = robots_.goalStatus(i).status;
      }
    }
    all_exhausted = all_exhausted && st.exhausted;
  }
  done_ = all_exhausted;
}

}  // namespace tmrrt::sim
