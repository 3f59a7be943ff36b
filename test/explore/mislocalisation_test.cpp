// The pipeline's localisation-failure handling (LocalisationMonitor in ExplorationSystem) through a
// synthetic RobotInterface: a robot whose map update contradicts its map is declared lost, its goal
// is cancelled and released, the merged map keeps its map from before the conflict and none of
// the corrupted cells, and it is taken back once its map agrees again (what a relocalised SLAM
// gives; the simulator never relocalises a kidnapped robot, so only this test shows the way back).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tmrrt/assigner/exploration_system.h"
#include "tmrrt/assigner/pipeline_config.h"

namespace tmrrt::assigner {
namespace {

using map2d::Cell;

constexpr double kRes = 0.05;  // [m/cell]

/// Set the cells whose centres lie in [x0, x1) x [y0, y1) [m].
void fillRect(map2d::Map2D& m, double x0, double y0, double x1, double y1, Cell c) {
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const Eigen::Vector2d p = m.cellToWorld(x, y);
      if (p.x() >= x0 && p.x() < x1 && p.y() >= y0 && p.y() < y1) m.set(x, y, c);
    }
}

/// A corridor [1, 12] x [1, 5] m with walls along y = 1 and y = 5 and at x = 1, open at the right
/// end; `x0`-`x1` [m] of it mapped.
void mapCorridor(map2d::Map2D& m, double x0, double x1) {
  fillRect(m, std::max(0.95, x0), 0.95, x1, 5.05, Cell::Occupied);
  fillRect(m, std::max(1.0, x0), 1.0, x1, 5.0, Cell::Free);
}

/// Two robots in the world frame (identity initial poses), maps set by the test; navigators accept
/// every goal and stay ACTIVE until cancelled.
class Fleet : public RobotInterface {
 public:
  Fleet() {
    map2d::GridInfo info;
    info.width = 260;
    info.height = 120;
    info.resolution = kRes;
    auto m0 = std::make_shared<map2d::Map2D>(info);
    mapCorridor(*m0, 0., 6.);
    maps_[0] = m0;
    maps_[1] = std::make_shared<map2d::Map2D>(info);
  }

  double now() const override { return now_; }
  std::size_t robotCount() const override { return 2; }
  std::string robotName(std::size_t i) const override { return "robot_" + std::to_string(i + 1); }
  std::optional<Pose2D> initialPose(std::size_t) const override { return Pose2D{}; }
  MapSnapshot map(std::size_t i) const override { return {maps_[i], stamps_[i]}; }
  std::optional<PoseStamped2D> pose(std::size_t i) const override {
    return PoseStamped2D{i == 0 ? Pose2D{3., 3., 0.} : Pose2D{8., 3., 0.}, now_};
  }
  StatusStamped goalStatus(std::size_t i) const override { return {status_[i], status_stamp_[i]}; }
  bool sendGoal(std::size_t i, const Pose2D&) override {
    ++goals[i];
    status_[i] = GoalStatus::Active;
    status_stamp_[i] = now_;
    return true;
  }
  void cancelGoal(std::size_t i) override {
    ++cancels[i];
    status_[i] = GoalStatus::Preempted;
    status_stamp_[i] = now_;
  }
  bool navigatorAvailable(std::size_t) const override { return true; }

  /// Publish robot 2's next map (a new object, as a SLAM node or the simulator does).
  void publish(std::shared_ptr<map2d::Map2D> m) {
    maps_[1] = std::move(m);
    stamps_[1] = now_;
  }
  std::shared_ptr<const map2d::Map2D> robot2Map() const { return maps_[1]; }

  double now_{0.};
  std::size_t goals[2]{0, 0};
  std::size_t cancels[2]{0, 0};

 private:
  std::shared_ptr<const map2d::Map2D> maps_[2];
  double stamps_[2]{0., -1.};  ///< [s] when each map arrived
  GoalStatus status_[2]{GoalStatus::NoGoal, GoalStatus::NoGoal};
  double status_stamp_[2]{-1., -1.};
};

/// Robot 2's map at second k: the corridor from x = 5 m to 8 + 0.3 k m.
std::shared_ptr<map2d::Map2D> robot2At(const map2d::Map2D& previous, int k) {
  auto m = std::make_shared<map2d::Map2D>(previous);
  mapCorridor(*m, 5., std::min(12., 8. + 0.3 * k));
  return m;
}

/// Scans written at a wrong pose: two walls across the floor robot 2 alone mapped (2 x 32 cells,
/// 1 m from every wall) and free cells behind the top wall (never seen by anyone).
void corrupt(map2d::Map2D& m) {
  fillRect(m, 6.2, 2.0, 7.8, 2.05, Cell::Occupied);
  fillRect(m, 6.2, 3.0, 7.8, 3.05, Cell::Occupied);
  fillRect(m, 7.0, 5.2, 9.0, 5.8, Cell::Free);
}

PipelineConfig config() {
  PipelineConfig c = loadPipelineConfig(std::string(TMRRT_SOURCE_DIR) + "/config/sim.yaml");
  c.pipeline.relocalisation_contradictions = 50;
  c.pipeline.relocalisation_rollback = 2.0;
  c.pipeline.relocalisation_recover_time = 5.0;
  return c;
}

Cell mergedAt(const ExplorationSystem& s, double x, double y) {
  const auto c = s.mergedMap().worldToCell(x, y);
  return c ? s.mergedMap().get(*c) : Cell::Unknown;
}

/// The merged map holds exactly robot 1's map fused (occupied > free > unknown) with `robot2`,
/// cell by cell over the robots' grid.
void expectMergedIs(const ExplorationSystem& s, const map2d::Map2D& robot1,
                    const map2d::Map2D& robot2) {
  std::size_t wrong = 0;
  for (int y = 0; y < robot1.height(); ++y)
    for (int x = 0; x < robot1.width(); ++x) {
      const Cell a = robot1.get(x, y), b = robot2.get(x, y);
      const Cell want = (a == Cell::Occupied || b == Cell::Occupied) ? Cell::Occupied
                        : (a == Cell::Free || b == Cell::Free)       ? Cell::Free
                                                                     : Cell::Unknown;
      const Eigen::Vector2d p = robot1.cellToWorld(x, y);
      wrong += mergedAt(s, p.x(), p.y()) != want;
    }
  EXPECT_EQ(wrong, 0u);
}

/// Run the pipeline at 20 Hz from fleet.now_ up to `until` [s]; robot 2 publishes `next(k)` at
/// every whole second k (none when it returns null).
template <typename Next>
void runUntil(Fleet& fleet, ExplorationSystem& system, double until, Next next) {
  while (fleet.now_ < until - 1e-9) {
    const double t = fleet.now_;
    const int k = static_cast<int>(std::lround(t));
    if (std::abs(t - k) < 1e-6)
      if (auto m = next(k)) fleet.publish(m);
    system.cycle();
    fleet.now_ = std::round((t + 0.05) * 100.) / 100.;
  }
}

TEST(Mislocalisation, AContradictingRobotIsLostItsGoalFreedItsOldMapKept) {
  Fleet fleet;
  ExplorationSystem system(fleet, config(), 1);
  std::vector<std::shared_ptr<const map2d::Map2D>> published;
  auto grow = [&](int k) {
    auto m = robot2At(*fleet.robot2Map(), k);
    published.push_back(m);
    return m;
  };
  runUntil(fleet, system, 10., grow);  // maps of 0..9 s
  ASSERT_FALSE(system.robots()[1].lost);
  ASSERT_TRUE(system.currentGoal(1).has_value()) << "robot 2 got no goal before the kidnap";
  const std::size_t goals_before = fleet.goals[1];
  EXPECT_EQ(mergedAt(system, 10.55, 3.), Cell::Free);  // mapped by robot 2 at 9 s

  // The kidnap: its map of 10 s holds the corrupted scans.
  runUntil(fleet, system, 10.5, [&](int k) {
    auto m = robot2At(*fleet.robot2Map(), k);
    corrupt(*m);
    return m;
  });
  const RobotView v = system.robots()[1];
  EXPECT_TRUE(v.lost);
  EXPECT_TRUE(v.mislocalised);
  EXPECT_FALSE(v.world_pose.has_value());
  EXPECT_EQ(system.counters().robots_lost, 1u);
  EXPECT_EQ(system.counters().mislocalisations, 1u);
  EXPECT_FALSE(system.robots()[0].lost);
  EXPECT_DOUBLE_EQ(system.localisationMonitor().conflictStamp(1), 10.);
  // Noticed at the first merge after the map arrived (pipeline.merge_rate 4 Hz).
  EXPECT_FALSE(system.currentGoal(1).has_value());
  EXPECT_EQ(fleet.cancels[1], 1u);

  // The merged map: robot 1's map and robot 2's map of 8 s (rollback 2 s), nothing else - no
  // corrupted cell, and its mapping of (8, 10] s dropped with it.
  ASSERT_EQ(system.localisationMonitor().mergeable(1), published[8]);
  expectMergedIs(system, *fleet.map(0).map, *published[8]);
  EXPECT_EQ(mergedAt(system, 7., 3.02), Cell::Free);
  EXPECT_EQ(mergedAt(system, 8., 5.5), Cell::Unknown);
  EXPECT_EQ(mergedAt(system, 10.55, 3.), Cell::Unknown);
  EXPECT_EQ(mergedAt(system, 10.25, 3.), Cell::Free);

  // It stays out while its map keeps the corruption, even when its updates are quiet.
  runUntil(fleet, system, 20., [&](int k) {
    auto m = robot2At(*fleet.robot2Map(), k);
    corrupt(*m);
    return m;
  });
  EXPECT_TRUE(system.robots()[1].lost);
  EXPECT_EQ(fleet.goals[1], goals_before);
  EXPECT_EQ(system.counters().robots_recovered, 0u);
  expectMergedIs(system, *fleet.map(0).map, *published[8]);
}

TEST(Mislocalisation, ARobotWhoseMapAgreesAgainIsTakenBack) {
  Fleet fleet;
  ExplorationSystem system(fleet, config(), 1);
  std::vector<std::shared_ptr<const map2d::Map2D>> published;
  runUntil(fleet, system, 10., [&](int k) {
    auto m = robot2At(*fleet.robot2Map(), k);
    published.push_back(m);
    return m;
  });
  runUntil(fleet, system, 15., [&](int k) {
    auto m = robot2At(*fleet.robot2Map(), k);
    corrupt(*m);
    return m;
  });
  ASSERT_TRUE(system.robots()[1].mislocalised);
  // Its SLAM relocalises at 15 s and rebuilds its map from the held one: it agrees again.
  std::shared_ptr<const map2d::Map2D> rebuilt = published[8];
  runUntil(fleet, system, 19.9, [&](int k) {
    auto m = robot2At(*rebuilt, k);
    rebuilt = m;
    return m;
  });
  EXPECT_TRUE(system.robots()[1].lost) << "taken back before relocalisation_recover_time";
  runUntil(fleet, system, 20.5, [&](int k) {
    auto m = robot2At(*rebuilt, k);
    rebuilt = m;
    return m;
  });
  const RobotView v = system.robots()[1];
  EXPECT_FALSE(v.lost);  // agreeing from 15 s to 20 s
  EXPECT_FALSE(v.mislocalised);
  EXPECT_TRUE(v.world_pose.has_value());
  EXPECT_EQ(system.counters().robots_recovered, 1u);
  EXPECT_EQ(system.localisationMonitor().mergeable(1), rebuilt);
  expectMergedIs(system, *fleet.map(0).map, *rebuilt);
  EXPECT_EQ(mergedAt(system, 11.5, 3.), Cell::Free);  // mapped after it came back
}

TEST(Mislocalisation, OrdinaryMappingIsNoConflict) {
  Fleet fleet;
  ExplorationSystem system(fleet, config(), 1);
  runUntil(fleet, system, 20., [&](int k) { return robot2At(*fleet.robot2Map(), k); });
  EXPECT_EQ(system.counters().robots_lost, 0u);
  EXPECT_EQ(system.counters().mislocalisations, 0u);
  EXPECT_EQ(system.localisationMonitor().maxQuietContradictions(1), 0u);
  expectMergedIs(system, *fleet.map(0).map, *fleet.map(1).map);
}

TEST(Mislocalisation, TheCheckCanBeTurnedOff) {
  Fleet fleet;
  PipelineConfig c = config();
  c.pipeline.relocalisation_check = false;
  ExplorationSystem system(fleet, c, 1);
  runUntil(fleet, system, 10., [&](int k) { return robot2At(*fleet.robot2Map(), k); });
  runUntil(fleet, system, 12., [&](int k) {
    auto m = robot2At(*fleet.robot2Map(), k);
    corrupt(*m);
    return m;
  });
  EXPECT_FALSE(system.robots()[1].lost);
  EXPECT_EQ(mergedAt(system, 7., 3.02), Cell::Occupied);  // the corrupted map is merged
}

/// Each of `bad` for pipeline.`key` is refused with a ParamError naming "pipeline.<key>".
void expectRefused(const std::string& key, std::initializer_list<const char*> bad) {
  for (const char* value : bad) {
    try {
      pipelineConfigFromYamlString("pipeline:\n  " + key + ": " + value + "\n", "t.yaml");
      ADD_FAILURE() << key << ": " << value << " was accepted";
    } catch (const ParamError& e) {
      EXPECT_EQ(e.key(), "pipeline." + key);
      EXPECT_EQ(e.file(), "t.yaml");
    }
  }
}

TEST(Mislocalisation, ParametersAreValidatedWithTheirKey) {
  expectRefused("relocalisation_check", {"maybe", "[1]"});
  expectRefused("relocalisation_window", {"-1", ".nan", ".inf", "x"});
  expectRefused("relocalisation_contradictions", {"0", "-3", "2.5", "x"});
  expectRefused("relocalisation_wall_margin", {"-0.1", "1.5", ".nan", ".inf"});
  expectRefused("relocalisation_max_yaw", {"-0.1", "1.5", ".nan"});
  expectRefused("relocalisation_max_shift", {"-0.1", "2.5", ".inf"});
  expectRefused("relocalisation_min_explained", {"-0.1", "1.01", ".nan"});
  expectRefused("relocalisation_min_near", {"-0.1", "1.01", ".inf"});
  expectRefused("relocalisation_min_explained_far", {"-0.1", "2", "x"});
  expectRefused("relocalisation_rollback", {"-1", ".nan", ".inf"});
  expectRefused("relocalisation_recover_time", {"-1", ".inf", "x"});
  const PipelineConfig c = pipelineConfigFromYamlString(
      "pipeline:\n  relocalisation_check: false\n  relocalisation_window: 5\n"
      "  relocalisation_contradictions: 80\n  relocalisation_wall_margin: 0.15\n"
      "  relocalisation_max_yaw: 0.2\n  relocalisation_max_shift: 0.5\n"
      "  relocalisation_min_explained: 0.6\n  relocalisation_rollback: 4\n"
      "  relocalisation_min_near: 0.2\n  relocalisation_min_explained_far: 0.8\n"
      "  relocalisation_recover_time: 20\n");
  const PipelineParams& p = c.pipeline;
  EXPECT_FALSE(p.relocalisation_check);
  EXPECT_DOUBLE_EQ(p.relocalisation_window, 5.);
  EXPECT_EQ(p.relocalisation_contradictions, 80);
  EXPECT_DOUBLE_EQ(p.relocalisation_wall_margin, 0.15);
  EXPECT_DOUBLE_EQ(p.relocalisation_max_yaw, 0.2);
  EXPECT_DOUBLE_EQ(p.relocalisation_max_shift, 0.5);
  EXPECT_DOUBLE_EQ(p.relocalisation_min_explained, 0.6);
  EXPECT_DOUBLE_EQ(p.relocalisation_min_near, 0.2);
  EXPECT_DOUBLE_EQ(p.relocalisation_min_explained_far, 0.8);
  EXPECT_DOUBLE_EQ(p.relocalisation_rollback, 4.);
  EXPECT_DOUBLE_EQ(p.relocalisation_recover_time, 20.);
  EXPECT_TRUE(PipelineParams{}.relocalisation_check);  // on by default
}

TEST(SoloExploration, ParametersAreValidatedWithTheirKey) {
  expectRefused("solo_exploration", {"maybe"});
  expectRefused("solo_min_frontier_cells", {"0", "-1", "2.5"});
  expectRefused("solo_goal_timeout", {"0", "-1", ".nan", ".inf"});
  expectRefused("solo_blacklist_radius", {"-0.1", "6", ".nan"});
  expectRefused("solo_min_goal_distance", {"-0.1", "5.5", ".inf"});
  const PipelineParams p = pipelineConfigFromYamlString(
                               "pipeline:\n  solo_exploration: false\n  solo_goal_timeout: 12\n")
                               .pipeline;
  EXPECT_FALSE(p.solo.enabled);
  EXPECT_DOUBLE_EQ(p.solo.goal_timeout, 12.);
  EXPECT_TRUE(PipelineParams{}.solo.enabled);
}

}  // namespace
}  // namespace tmrrt::assigner
