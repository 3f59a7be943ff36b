#include "tmrrt/octomap_merge/map_merger.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "merger_slot.h"
#include "tmrrt/octomap_merge/cleanup.h"
#include "tmrrt/octomap_merge/warp.h"

namespace tmrrt::octomap_merge {

const char* toString(PoseSource s) {
  switch (s) {
    case PoseSource::Known:
      return "known";
    case PoseSource::Reference:
      return "reference";
    case PoseSource::Estimated:
      return "estimated";
    case PoseSource::Pending:
      return "pending";
  }
  return "?";
}

namespace {

bool sameInfo(const map2d::GridInfo& a, const map2d::GridInfo& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin_x == b.origin_x && a.origin_y == b.origin_y;
}
bool samePose(const Pose2D& a, const Pose2D& b) {
  return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
}

void checkLogOdds(std::size_t i, const RobotInput& in) {
  if (!in.log_odds) return;
  const std::string who = "robot " + std::to_string(i) + ": log_odds ";
  if (in.log_odds->type() != CV_32F) throw std::invalid_argument(who + "must be CV_32F");
  if (!in.map) throw std::invalid_argument(who + "given without a map");
  if (in.log_odds->rows != in.map->height() || in.log_odds->cols != in.map->width())
    throw std::invalid_argument(who + "is " + std::to_string(in.log_odds->cols) + " x " +
                                std::to_string(in.log_odds->rows) + ", the map " +
                                std::to_string(in.map->width()) + " x " +
                                std::to_string(in.map->height()));
}

}  // namespace

MapMerger::MapMerger(MergeParams params) : params_(std::move(params)) {
  params_.validate();
  if (params_.world_bounds) {
    grid_ = *params_.world_bounds;
  } else {
    grid_ = map2d::GridInfo{0, 0, params_.resolution, params_.anchor_x, params_.anchor_y};
  }
  resetGrid();
  result_.map = &merged_;
  result_.cleaned = params_.cleanup.enabled ? &cleaned_ : nullptr;
}

MapMerger::~MapMerger() {
  if (job_ && job_->result.valid()) job_->result.wait();
}

std::size_t MapMerger::robotCount() const {
  return slots_.size();
}

void MapMerger::setRobot(std::size_t i, RobotInput input) {
  if (input.init_pose && !input.init_pose->isFinite())
    throw std::invalid_argument("robot " + std::to_string(i) + ": init_pose must be finite");
  checkLogOdds(i, input);
  if (i >= slots_.size()) slots_.resize(i + 1);
  Slot& s = slots_[i];
  const bool pose_changed = s.input.init_pose.has_value() != input.init_pose.has_value() ||
                            (input.init_pose && !samePose(*s.input.init_pose, *input.init_pose));
  if (pose_changed) {
    // A different frame: an earlier estimate no longer applies. (A new map object alone is the
    // robot's next map in the same frame: the pipeline and the ROS node pass a new snapshot on
    // every update, and each reset cost a global search and dropped the robot from the merge
    // until it was accepted again.)
    s.forgetEstimate();
  }
  if (s.input.log_odds != input.log_odds) s.force = true;
  s.input = std::move(input);
  s.set = true;
}

void MapMerger::setRobot(std::size_t i, std::shared_ptr<const map2d::Map2D> map,
                         std::optional<Pose2D> init_pose, std::shared_ptr<const cv::Mat> log_odds) {
  setRobot(i, RobotInput{std::move(map), init_pose, std::move(log_odds)});
}

void MapMerger::markChanged(std::size_t i) {
  if (i >= slots_.size())
    throw std::out_of_range("MapMerger::markChanged: robot " + std::to_string(i) + " is not set");
  slots_[i].force = true;
}

void MapMerger::resetEstimate(std::size_t i) {
  if (i >= slots_.size())
    throw std::out_of_range("MapMerger::resetEstimate: robot " + std::to_string(i) + " is not set");
  Slot& s = slots_[i];
  s.forgetEstimate();
  if (s.source == PoseSource::Estimated) {  // not placed any more until the next merge decides
    s.pose.reset();
    s.source = PoseSource::Pending;
  }
}

void MapMerger::updatePoses() {
  bool any_known = false;
  for (const Slot& s : slots_) any_known |= s.set && s.input.init_pose.has_value();
  if (any_known && frame_owner_) {
    // The world switches from a reference robot's frame to the known poses' frame: estimates made
    // in the old frame are void.
    for (Slot& s : slots_) {
      s.estimate.reset();
      s.accepted.reset();
    }
  }
  std::optional<std::size_t> reference;
  if (!any_known) {
    for (std::size_t i = 0; i < slots_.size() && !reference; ++i)
      if (slots_[i].set && slots_[i].hasKnownCells()) reference = i;
  }
  if (any_known != frame_known_ || reference != frame_owner_) ++world_version_;
  frame_known_ = any_known;
  frame_owner_ = reference;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    s.pose.reset();
    s.source = PoseSource::Pending;
    if (!s.set) continue;
    if (s.input.init_pose) {
      s.pose = *s.input.init_pose;
      s.source = PoseSource::Known;
    } else if (reference && *reference == i) {
      if (s.estimate) {  // it was estimated against an earlier reference: drop that
        s.estimate.reset();
        s.accepted.reset();
      }
      s.pose = Pose2D{};
      s.source = PoseSource::Reference;
    } else if (s.estimate) {
      s.pose = *s.estimate;
      s.source = PoseSource::Estimated;
    }
  }
}

bool MapMerger::updateGrid() {
  if (params_.world_bounds) return false;
  const double res = grid_.resolution;
  const long step = std::max<long>(1, std::lround(params_.grow_step_m / res));
  // Required box in lattice cells (relative to the anchor).
  long x0 = std::numeric_limits<long>::max(), y0 = x0, x1 = std::numeric_limits<long>::min(),
       y1 = x1;
  for (const Slot& s : slots_) {
    if (!s.pose || !s.input.map || s.input.map->empty()) continue;
    const auto& in = s.input.map->info();
    const double w = in.width * in.resolution, h = in.height * in.resolution;
    const Eigen::Vector2d o(in.origin_x, in.origin_y);
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                     Eigen::Vector2d(0, h), Eigen::Vector2d(w, h)}) {
      const Eigen::Vector2d p = s.pose->apply(o + c);
      const double cx = (p.x() - params_.anchor_x) / res, cy = (p.y() - params_.anchor_y) / res;
      x0 = std::min(x0, static_cast<long>(std::floor(cx)));
      y0 = std::min(y0, static_cast<long>(std::floor(cy)));
      x1 = std::max(x1, static_cast<long>(std::ceil(cx)));
      y1 = std::max(y1, static_cast<long>(std::ceil(cy)));
    }
  }
  if (x0 > x1) return false;  // nothing placed yet
  const long gx0 = std::lround((grid_.origin_x - params_.anchor_x) / res);
  const long gy0 = std::lround((grid_.origin_y - params_.anchor_y) / res);
  if (grid_.width > 0 && x0 >= gx0 && y0 >= gy0 && x1 <= gx0 + grid_.width &&
      y1 <= gy0 + grid_.height)
    return false;
  auto floorStep = [step](long v) {
    return (v >= 0 ? v / step : -((-v + step - 1) / step)) * step;
  };
  auto ceilStep = [&](long v) { return -floorStep(-v); };
  long nx0 = floorStep(x0), ny0 = floorStep(y0), nx1 = ceilStep(x1), ny1 = ceilStep(y1);
  if (grid_.width > 0) {
    nx0 = std::min(nx0, gx0);
    ny0 = std::min(ny0, gy0);
    nx1 = std::max(nx1, gx0 + grid_.width);
    ny1 = std::max(ny1, gy0 + grid_.height);
  }
  map2d::GridInfo g{static_cast<int>(std::min<long>(nx1 - nx0, map2d::kMaxGridSide + 1L)),
                    static_cast<int>(std::min<long>(ny1 - ny0, map2d::kMaxGridSide + 1L)), res,
                    params_.anchor_x + nx0 * res, params_.anchor_y + ny0 * res};
  g.validate("merged grid (robot maps placed too far apart?)");
  grid_ = g;
  ++grid_version_;
  resetGrid();
  return true;
}

void MapMerger::resetGrid() {
  merged_ = map2d::Map2D(grid_);
  cleaned_ = map2d::Map2D(grid_);
  state_ = cv::Mat(grid_.height, grid_.width, CV_8U, cv::Scalar(kStateUnknown));
  cleaned_state_ = state_.clone();
  constexpr int t = map2d::Map2D::kTileSize;
  tiles_x_ = (grid_.width + t - 1) / t;
  tiles_y_ = (grid_.height + t - 1) / t;
  dirty_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y_, 0);
  removed_.assign(dirty_.size(), 0);
}

cv::Rect MapMerger::tileRect(int tx, int ty) const {
  constexpr int t = map2d::Map2D::kTileSize;
  return cv::Rect(tx * t, ty * t, t, t) & cv::Rect(0, 0, grid_.width, grid_.height);
}

bool MapMerger::tiledLayer(const map2d::Map2D& m) const {
  return params_.fusion == FusionMode::Max && grid_.resolution / m.resolution() <= 1.01;
}

std::vector<cv::Rect> MapMerger::tilesIn(const cv::Rect& area) const {
  std::vector<cv::Rect> rects;
  if (area.empty()) return rects;
  constexpr int t = map2d::Map2D::kTileSize;
  for (int ty = area.y / t; ty <= (area.y + area.height - 1) / t; ++ty)
    for (int tx = area.x / t; tx <= (area.x + area.width - 1) / t; ++tx)
      rects.push_back(tileRect(tx, ty) & area);
  return rects;
}

MapMerger::Refresh MapMerger::refreshLayer(Slot& s, bool force) {
  const map2d::Map2D& m = *s.input.map;
  const bool same_frame = s.cached && !force && !s.force && sameInfo(s.cached_info, m.info()) &&
                          s.cached_lo == s.input.log_odds.get() &&
                          samePose(s.cached_pose, *s.pose) &&
                          s.cached_grid_version == grid_version_;
  if (same_frame && s.cached_map == &m && s.cached_rev == m.revision()) return Refresh::None;
  if (same_frame) {
    const std::optional<std::size_t> tiles = partialRefresh(s);
    if (tiles) {
      s.cached_map = &m;
      s.cached_rev = m.revision();
      return *tiles > 0 ? Refresh::Partial : Refresh::None;
    }
  }
  checkLogOdds(static_cast<std::size_t>(&s - slots_.data()), s.input);
  s.roi = coveredRect(m.info(), *s.pose, grid_);
  s.seen_tiles.clear();
  if (!s.roi.empty() && !m.empty() && tiledLayer(m)) {
    s.state.create(s.roi.size(), CV_8U);
    warpStatesInto(m, *s.pose, grid_, s.roi, tilesIn(s.roi), s.state);
    s.log_odds.release();
    s.seen_tiles = m.tileStamps();
  } else if (!s.roi.empty() && !m.empty()) {
    const cv::Mat src = toStateImage(m);
    s.state = warpToGrid(src, m.info(), *s.pose, grid_, s.roi);
    if (params_.fusion == FusionMode::LogOdds) {
      cv::Mat lo;
      if (s.input.log_odds) {
        lo = *s.input.log_odds;
      } else {
        lo = cv::Mat(src.size(), CV_32F, cv::Scalar(0.f));
        lo.setTo(cv::Scalar(params_.map_free_logodds), src == kStateFree);
        lo.setTo(cv::Scalar(params_.map_occupied_logodds), src == kStateOccupied);
      }
      s.log_odds = warpToGrid(lo, m.info(), *s.pose, grid_, s.roi);
    }
  } else {
    s.roi = cv::Rect();
    s.state.release();
    s.log_odds.release();
  }
  s.cached = true;
  s.force = false;
  s.cached_map = &m;
  s.cached_rev = m.revision();
  s.cached_info = m.info();
  s.cached_lo = s.input.log_odds.get();
  s.cached_pose = *s.pose;
  s.cached_grid_version = grid_version_;
  return Refresh::Full;
}

std::optional<std::size_t> MapMerger::partialRefresh(Slot& s) {
  const map2d::Map2D& m = *s.input.map;
  const std::vector<map2d::TileStamp>& now = m.tileStamps();
  if (!tiledLayer(m) || s.roi.empty() || s.seen_tiles.size() != now.size()) return std::nullopt;
  // Merged tiles under the map tiles that changed since the layer was warped.
  constexpr int t = map2d::Map2D::kTileSize;
  std::vector<std::uint8_t> mark(dirty_.size(), 0);
  for (int ty = 0; ty < m.tilesY(); ++ty) {
    for (int tx = 0; tx < m.tilesX(); ++tx) {
      const std::size_t k = static_cast<std::size_t>(ty) * m.tilesX() + tx;
      if (now[k] == s.seen_tiles[k]) continue;
      map2d::GridInfo sub = m.info();
      sub.origin_x += tx * t * sub.resolution;
      sub.origin_y += ty * t * sub.resolution;
      sub.width = std::min(t, m.width() - tx * t);
      sub.height = std::min(t, m.height() - ty * t);
      const cv::Rect area = coveredRect(sub, *s.pose, grid_) & s.roi;
      if (area.empty()) continue;
      for (int gy = area.y / t; gy <= (area.y + area.height - 1) / t; ++gy)
        for (int gx = area.x / t; gx <= (area.x + area.width - 1) / t; ++gx)
          mark[static_cast<std::size_t>(gy) * tiles_x_ + gx] = 1;
    }
  }
  std::vector<cv::Rect> rects;
  for (int gy = 0; gy < tiles_y_; ++gy) {
    for (int gx = 0; gx < tiles_x_; ++gx) {
      const std::size_t k = static_cast<std::size_t>(gy) * tiles_x_ + gx;
      if (!mark[k]) continue;
      // The same pieces as the full warp (tilesIn(roi)), so a tile reads the same either way.
      const cv::Rect r = tileRect(gx, gy) & s.roi;
      if (r.empty()) continue;
      rects.push_back(r);
      dirty_[k] = 1;
    }
  }
  warpStatesInto(m, *s.pose, grid_, s.roi, rects, s.state);
  s.seen_tiles = now;
  return rects.size();
}

void MapMerger::compose(cv::Mat& state, std::optional<std::size_t> exclude) const {
  state.create(grid_.height, grid_.width, CV_8U);
  state.setTo(cv::Scalar(kStateUnknown));
  if (params_.fusion == FusionMode::Max) {
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const Slot& s = slots_[i];
      if (!s.in_merge || s.roi.empty() || (exclude && *exclude == i)) continue;
      cv::Mat dst = state(s.roi);
      cv::max(dst, s.state, dst);
    }
    return;
  }
  cv::Mat sum(grid_.height, grid_.width, CV_32F, cv::Scalar(0.f));
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    if (!s.in_merge || s.roi.empty() || (exclude && *exclude == i)) continue;
    cv::Mat dst = sum(s.roi);
    dst += s.log_odds;
  }
  state.setTo(cv::Scalar(kStateFree), sum < params_.free_logodds);
  state.setTo(cv::Scalar(kStateOccupied), sum > params_.occupied_logodds);
}

const MergeResult& MapMerger::merge(double time_s) {
  if (!std::isfinite(time_s))
    throw std::invalid_argument("MapMerger::merge: time_s must be finite");
  updatePoses();
  const std::uint64_t grid_before = grid_version_;
  updateGrid();
  std::fill(dirty_.begin(), dirty_.end(), 0);
  bool layers_changed = false;
  bool full = false;  // recompose the whole grid (else only the dirty_ tiles)
  // Place every robot with a transform.
  for (Slot& s : slots_) {
    s.rewarped = false;
    const bool was_in = s.in_merge;
    s.in_merge = s.set && s.pose.has_value() && s.input.map != nullptr;
    if (s.in_merge) {
      const Refresh r = refreshLayer(s, false);
      s.rewarped = r != Refresh::None;
      full = full || r == Refresh::Full;
    }
    if (was_in != s.in_merge) full = true;
    if (s.rewarped || was_in != s.in_merge) layers_changed = true;
  }
  if (layers_changed) ++anchored_version_;
  // Estimate the robots that have no transform yet (and re-estimate the estimated ones).
  const std::uint64_t anchored_before = anchored_version_;
  estimatePending(time_s);
  if (anchored_version_ != anchored_before) layers_changed = full = true;
  for (Slot& s : slots_) {
    if (s.in_merge && s.cached_grid_version != grid_version_) {  // the grid grew meanwhile
      refreshLayer(s, true);
      s.rewarped = true;
    }
  }
  std::size_t rewarped = 0;
  for (const Slot& s : slots_) rewarped += s.rewarped;
  const bool grid_changed = grid_version_ != grid_before;
  full = full || grid_changed;

  result_.changed_cells = 0;
  result_.recomposed_tiles = 0;
  result_.full = false;
  if (full) {
    writeFull();
  } else if (layers_changed) {
    writeTiles();
  }
  result_.rewarped = rewarped;
  result_.grid_changed = grid_changed;
  result_.time = time_s;
  publish(grid_changed);
  return result_;
}

void MapMerger::writeFull() {
  compose(state_, std::nullopt);
  stateToOccupancy(state_, buffer_);
  result_.changed_cells = merged_.assign(buffer_);
  if (params_.cleanup.enabled) {
    state_.copyTo(cleaned_state_);
    cleanupStateImage(cleaned_state_, params_.cleanup);
    stateToOccupancy(cleaned_state_, buffer_);
    cleaned_.assign(buffer_);
    countRemoved(std::vector<std::uint8_t>(dirty_.size(), 1));
  }
  result_.recomposed_tiles = dirty_.size();
  result_.full = true;
}

namespace {

/// Write the states of `area` of a state image into a map; returns the cells that changed.
std::size_t writeArea(const cv::Mat& state, const cv::Rect& area, map2d::Map2D& map) {
  static constexpr map2d::Cell kCells[3] = {map2d::Cell::Unknown, map2d::Cell::Free,
                                            map2d::Cell::Occupied};
  std::size_t changed = 0;
  for (int y = area.y; y < area.y + area.height; ++y) {
    const std::uint8_t* row = state.ptr<std::uint8_t>(y);
    for (int x = area.x; x < area.x + area.width; ++x) {
      const map2d::Cell c = kCells[std::min<std::uint8_t>(row[x], 2)];
      if (map.cellUnchecked(x, y) != c) changed += map.set(x, y, c);
    }
  }
  return changed;
}

}  // namespace

void MapMerger::writeTiles() {
  // Recompose and write the dirty tiles.
  std::size_t n = 0;
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      if (!dirty_[static_cast<std::size_t>(ty) * tiles_x_ + tx]) continue;
      const cv::Rect r = tileRect(tx, ty);
      cv::Mat dst = state_(r);
      dst.setTo(cv::Scalar(kStateUnknown));
      for (const Slot& s : slots_) {
        if (!s.in_merge || s.roi.empty()) continue;
        const cv::Rect part = r & s.roi;
        if (part.empty()) continue;
        cv::Mat d = state_(part);
        cv::max(d, s.state(part - s.roi.tl()), d);
      }
      result_.changed_cells += writeArea(state_, r, merged_);
      ++n;
    }
  }
  result_.recomposed_tiles = n;
  if (!params_.cleanup.enabled || n == 0) return;
  // Clean around each horizontal run of dirty tiles. A changed cell changes the opening within
  // `reach` cells, and the opening of a window is exact `reach` cells inside its edges.
  const int reach = 2 * params_.cleanup.iterations * (params_.cleanup.kernel_size / 2);
  const cv::Rect image(0, 0, grid_.width, grid_.height);
  std::vector<std::uint8_t> recount(dirty_.size(), 0);
  constexpr int t = map2d::Map2D::kTileSize;
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      if (!dirty_[static_cast<std::size_t>(ty) * tiles_x_ + tx]) continue;
      int end = tx;
      while (end + 1 < tiles_x_ && dirty_[static_cast<std::size_t>(ty) * tiles_x_ + end + 1]) ++end;
      const cv::Rect run = tileRect(tx, ty) | tileRect(end, ty);
      const cv::Rect out =
          cv::Rect(run.x - reach, run.y - reach, run.width + 2 * reach, run.height + 2 * reach) &
          image;
      const cv::Rect in =
          cv::Rect(out.x - reach, out.y - reach, out.width + 2 * reach, out.height + 2 * reach) &
          image;
      cv::Mat window = state_(in).clone();
      cleanupStateImage(window, params_.cleanup);
      window(out - in.tl()).copyTo(cleaned_state_(out));
      writeArea(cleaned_state_, out, cleaned_);
      for (int gy = out.y / t; gy <= (out.y + out.height - 1) / t; ++gy)
        for (int gx = out.x / t; gx <= (out.x + out.width - 1) / t; ++gx)
          recount[static_cast<std::size_t>(gy) * tiles_x_ + gx] = 1;
      tx = end;
    }
  }
  countRemoved(recount);
}

void MapMerger::countRemoved(const std::vector<std::uint8_t>& tiles) {
  std::size_t total = 0;
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::size_t k = static_cast<std::size_t>(ty) * tiles_x_ + tx;
      if (tiles[k]) {
        const cv::Rect r = tileRect(tx, ty);
        std::size_t n = 0;
        for (int y = r.y; y < r.y + r.height; ++y) {
          const std::uint8_t* a = state_.ptr<std::uint8_t>(y);
          const std::uint8_t* c = cleaned_state_.ptr<std::uint8_t>(y);
          for (int x = r.x; x < r.x + r.width; ++x)
            n += a[x] == kStateFree && c[x] == kStateUnknown;
        }
        removed_[k] = n;
      }
      total += removed_[k];
    }
  }
  result_.cleanup_removed = total;
}

void MapMerger::publish(bool /*grid_changed*/) {
  result_.map = &merged_;
  result_.cleaned = params_.cleanup.enabled ? &cleaned_ : nullptr;
  result_.robots.assign(slots_.size(), RobotStatus{});
  result_.left_out.clear();
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    RobotStatus& st = result_.robots[i];
    st.robot = i;
    st.source = s.source;
    st.world_from_map = s.pose;
    st.rewarped = s.rewarped;
    st.attempts = s.attempts;
    st.last_attempt_time = s.attempts > 0 ? s.last_attempt_time : 0.;
    st.last_attempt = s.last_attempt;
    st.accepted = s.accepted;
    st.best_confidence = s.best_confidence;
    st.estimating = job_ && job_->robot == i;
    st.merged = s.in_merge;
    if (s.in_merge && s.input.map)
      st.extends_outside = extendsOutside(s.input.map->info(), *s.pose, grid_);
    if (!s.set) {
      st.reason = "no input set for this robot";
    } else if (!s.input.map) {
      st.reason = "no map yet";
    } else if (!s.pose) {
      if (!s.hasKnownCells())
        st.reason = "pose unknown and the map has no known cell to match";
      else if (st.estimating)
        st.reason = "pose unknown: estimating in the background (best confidence so far " +
                    std::to_string(s.best_confidence) + ")";
      else if (s.attempts == 0)
        st.reason = "pose unknown: no other map in the merge to match against yet";
      else
        st.reason = "pose unknown: no accepted estimate yet (best confidence " +
                    std::to_string(s.best_confidence) + ", last: " + s.last_attempt.reason + ")";
    }
    if (!st.merged) result_.left_out.push_back(i);
  }
}

std::optional<Pose2D> MapMerger::worldFromMap(std::size_t i) const {
  if (i >= slots_.size()) return std::nullopt;
  return slots_[i].pose;
}

std::optional<Eigen::Vector2d> MapMerger::mapToWorld(std::size_t i,
                                                     const Eigen::Vector2d& p) const {
  const auto t = worldFromMap(i);
  if (!t) return std::nullopt;
  return t->apply(p);
}

std::optional<Eigen::Vector2d> MapMerger::worldToMap(std::size_t i,
                                                     const Eigen::Vector2d& p) const {
  const auto t = worldFromMap(i);
  if (!t) return std::nullopt;
  return t->inverse().apply(p);
}

std::optional<Pose2D> MapMerger::mapToWorld(std::size_t i, const Pose2D& pose) const {
  const auto t = worldFromMap(i);
  if (!t) return std::nullopt;
  return *t * pose;
}

std::optional<Pose2D> MapMerger::worldToMap(std::size_t i, const Pose2D& pose) const {
  const auto t = worldFromMap(i);
  if (!t) return std::nullopt;
  return t->inverse() * pose;
}

}  // namespace tmrrt::octomap_merge
