// Merging N robot maps into one world map, with known and/or estimated initial poses.
//
// Frames: robot i's map frame is the frame its Map2D coordinates are in (its SLAM frame). The
// merged frame ("world") is the frame of the known initial poses: `init_pose` of robot i is the
// pose of its map frame in the world, p_world = R(yaw) p_map + (x, y) [m]. When no robot has a
// known pose, the first robot (lowest index) with a non-empty map becomes the reference: the world
// is its map frame. The merged grid is fixed or grows anchored (MergeParams); either way a world
// point never changes its merged cell. See doc/octomap_merge.md.
//
// Incremental: each robot's warped layer is cached; merge() re-warps only robots whose map
// (pointer, revision() or geometry), log-odds layer pointer or transform changed. With max fusion
// and a robot map no finer than the merged grid, a robot whose geometry and transform stayed
// re-warps only the merged tiles (Map2D::kTileSize cells square) under the tiles of its map whose
// TileStamp changed, and only those merged tiles are recomposed, written and cleaned (the cleanup
// window around them is exact: an opening reaches 2 * iterations * (kernel_size / 2) cells).
// Anything else (first merge, new transform, grid growth, log-odds fusion) recomposes the whole
// grid. Either way only changed cells are written to the merged Map2Ds.
//
// Not thread-safe: the caller must not write the robots' maps while merge() runs. With
// EstimationParams::background an estimation attempt runs on a worker thread on copies of the
// maps it needs (the caller may go on writing its maps); the destructor waits for it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tmrrt/map2d/map2d.h"
#include "tmrrt/octomap_merge/params.h"
#include "tmrrt/octomap_merge/pose2d.h"
#include "tmrrt/octomap_merge/pose_estimation.h"

namespace tmrrt::octomap_merge {

/// \brief One robot's input: its map, optionally its known initial pose and a log-odds layer.
struct RobotInput {
  std::shared_ptr<const map2d::Map2D> map;  ///< null = no map yet (the robot is left out)
  std::optional<Pose2D> init_pose;          ///< world <- map frame; nullopt = estimate it
  /// Optional per-cell log-odds (CV_32F, map.height() rows x map.width() cols, row 0 = map row 0;
  /// 0 = no information). Used by FusionMode::LogOdds; without it the map's cell states give
  /// MergeParams::map_{occupied,free}_logodds. Has no revision: pass a new pointer or call
  /// MapMerger::markChanged() when it changes in place.
  std::shared_ptr<const cv::Mat> log_odds;
};

/// Where a robot's transform to the world comes from.
enum class PoseSource {
  Known,      ///< init_pose given
  Reference,  ///< no robot has a known pose; this robot's map frame is the world (identity)
  Estimated,  ///< accepted feature-based estimate
  Pending     ///< unknown and not (yet) estimated: the robot is left out of the merge
};
const char* toString(PoseSource s);

/// \brief What the merger did with one robot in the last merge().
struct RobotStatus {
  std::size_t robot{0};
  PoseSource source{PoseSource::Pending};
  bool merged{false};                    ///< its map is part of the merged map
  std::string reason;                    ///< why it is left out (empty when merged)
  std::optional<Pose2D> world_from_map;  ///< known, reference or accepted transform
  bool rewarped{false};                  ///< its layer was re-warped in this merge
  bool extends_outside{false};           ///< fixed world: part of its map lies outside (clipped)
  // Estimation (robots without a known pose).
  int attempts{0};                          ///< estimation attempts so far
  double last_attempt_time{0.};             ///< [s] merge time of the last attempt
  TransformEstimate last_attempt;           ///< the last attempt, accepted or not
  std::optional<EstimateQuality> accepted;  ///< quality of the accepted (kept) estimate
  double best_confidence{0.};               ///< best confidence of any attempt so far
  bool estimating{false};  ///< an attempt is running (EstimationParams::background)
};

/// \brief The outcome of merge(). The map pointers are owned by the merger and stay valid (and
/// are updated in place) until the next merge() or the merger's destruction.
struct MergeResult {
  const map2d::Map2D* map{nullptr};      ///< the merged map, in the world frame
  const map2d::Map2D* cleaned{nullptr};  ///< cleaned merged map; nullptr when cleanup is off
  std::vector<RobotStatus> robots;       ///< one per robot slot, index = robot
  std::vector<std::size_t> left_out;     ///< robots not in the merged map (see their reason)
  std::size_t rewarped{0};               ///< layers re-warped (wholly or in part) in this merge
  std::size_t recomposed_tiles{0};       ///< merged tiles recomposed (all of them on a full merge)
  bool full{false};                      ///< the whole grid was recomposed
  std::size_t changed_cells{0};          ///< merged cells that changed
  std::size_t cleanup_removed{0};        ///< free cells the cleanup turned unknown
  bool grid_changed{false};              ///< the merged grid grew (the maps were rebuilt)
  double time{0.};                       ///< [s] the time passed to merge()
};

/// \brief Merges robot maps (known or estimated poses) into one OctoMap-backed world map.
class MapMerger {
 public:
  /// Validates the parameters (std::invalid_argument naming the parameter).
  explicit MapMerger(MergeParams params = {});
  ~MapMerger();
  MapMerger(const MapMerger&) = delete;
  MapMerger& operator=(const MapMerger&) = delete;

  /// Set or replace robot i's input (slots grow as needed; unset slots are left out and reported).
  /// A new map object is the robot's next map in the same map frame (a SLAM map snapshot): an
  /// estimated transform is kept. A changed init_pose, or resetEstimate(), starts over.
  /// Throws std::invalid_argument naming the robot and the field on a non-finite pose or a
  /// log-odds layer that is not CV_32F of the map's size.
  void setRobot(std::size_t i, RobotInput input);
  void setRobot(std::size_t i, std::shared_ptr<const map2d::Map2D> map,
                std::optional<Pose2D> init_pose, std::shared_ptr<const cv::Mat> log_odds = nullptr);
  /// Force a re-warp of robot i at the next merge (e.g. its log-odds layer changed in place).
  void markChanged(std::size_t i);
  /// Robot i's map frame changed (e.g. its SLAM restarted): forget its estimated transform and
  /// attempts; it is left out until a new estimate is accepted. No effect on a known pose.
  void resetEstimate(std::size_t i);
  std::size_t robotCount() const;

  /// Merge at time `time_s` [s] (drives the estimation period; never read from a clock).
  const MergeResult& merge(double time_s);
  const MergeResult& result() const { return result_; }
  const map2d::Map2D& map() const { return merged_; }
  const map2d::Map2D* cleanedMap() const { return params_.cleanup.enabled ? &cleaned_ : nullptr; }
  const MergeParams& params() const { return params_; }

  // --- frames (answer nullopt while robot i's transform is unknown) ----------------------------
  std::optional<Pose2D> worldFromMap(std::size_t i) const;
  std::optional<Eigen::Vector2d> mapToWorld(std::size_t i, const Eigen::Vector2d& p_map) const;
  std::optional<Eigen::Vector2d> worldToMap(std::size_t i, const Eigen::Vector2d& p_world) const;
  std::optional<Pose2D> mapToWorld(std::size_t i, const Pose2D& pose_map) const;
  std::optional<Pose2D> worldToMap(std::size_t i, const Pose2D& pose_world) const;

 private:
  struct Slot;
  enum class Refresh { None, Partial, Full };
  void updatePoses();
  void estimatePending(double time_s);
  /// \brief What an attempt is made on [known cells].
  struct Evidence {
    std::size_t own{0};              ///< of the robot's map
    std::size_t reference_known{0};  ///< of the other merged maps
  };
  /// The evidence of robot i's next attempt if one is due at `time_s` (a first attempt, or the
  /// period passed and a map grew by regrow_fraction); `known` caches known cells per robot.
  std::optional<Evidence> attemptDue(std::size_t i, double time_s,
                                     std::vector<std::optional<std::size_t>>& known) const;
  /// Record that an attempt on `s` starts at `time_s` on `ev`.
  void startAttempt(Slot& s, double time_s, const Evidence& ev);
  /// \brief A finished attempt, and how its robot's kept transform scored on the same maps.
  struct Attempt {
    TransformEstimate estimate;
    std::optional<double> kept_score;  ///< map score of the kept transform, refined (map search)
  };
  /// One attempt: estimate `moving` in `reference`, scoring `kept` (if any) on the same maps.
  static Attempt runAttempt(const cv::Mat& reference, const map2d::GridInfo& reference_grid,
                            const cv::Mat& moving, const map2d::GridInfo& moving_grid,
                            const EstimationParams& params, const std::optional<Pose2D>& kept);
  /// Apply a finished attempt on robot i: the newest accepted estimate replaces the kept one,
  /// unless it places the map elsewhere (beyond distinct_m / distinct_deg) and the kept transform
  /// scores at least as well on the current maps (without the map search: unless its confidence
  /// is lower). Places the robot.
  void finishAttempt(std::size_t i, const Attempt& attempt);
  /// Background mode: apply the attempt in flight if it finished, start the next one if none runs.
  void estimateInBackground(double time_s);
  bool updateGrid();
  void resetGrid();
  Refresh refreshLayer(Slot& s, bool force);
  /// Re-warp the merged tiles under the changed tiles of s's map; nullopt if s needs a full warp.
  std::optional<std::size_t> partialRefresh(Slot& s);
  bool tiledLayer(const map2d::Map2D& m) const;
  std::vector<cv::Rect> tilesIn(const cv::Rect& area) const;
  void compose(cv::Mat& state, std::optional<std::size_t> exclude) const;
  void writeFull();
  void writeTiles();
  void countRemoved(const std::vector<std::uint8_t>& tiles);
  cv::Rect tileRect(int tx, int ty) const;
  void publish(bool grid_changed);

  MergeParams params_;
  std::vector<Slot> slots_;
  map2d::GridInfo grid_;
  std::uint64_t grid_version_{0};
  std::uint64_t anchored_version_{0};  ///< bumps whenever a merged layer changes
  /// Bumps whenever the world frame changes (another reference robot, or known poses appear):
  /// an attempt started before matched against a frame that is gone.
  std::uint64_t world_version_{0};
  /// The reference robot whose map frame is the world (nullopt: known poses, or no map yet).
  std::optional<std::size_t> frame_owner_;
  bool frame_known_{false};  ///< the world is the known poses' frame
  /// \brief A background attempt in flight.
  struct Job {
    std::size_t robot{0};
    std::uint64_t generation{0};     ///< the slot's estimate generation when it started
    std::uint64_t world_version{0};  ///< world_version_ when it started
    std::future<Attempt> result;
  };
  std::optional<Job> job_;
  std::size_t next_job_robot_{0};     ///< round robin over the robots due
  cv::Mat state_;                     ///< composed merged states
  cv::Mat cleaned_state_;             ///< state_ after the cleanup (cleanup enabled only)
  int tiles_x_{0}, tiles_y_{0};       ///< merged grid tiles
  std::vector<std::uint8_t> dirty_;   ///< merged tiles to recompose in this merge
  std::vector<std::size_t> removed_;  ///< per merged tile: free cells the cleanup removed
  std::vector<std::int8_t> buffer_;
  map2d::Map2D merged_;
  map2d::Map2D cleaned_;
  MergeResult result_;
};

}  // namespace tmrrt::octomap_merge
