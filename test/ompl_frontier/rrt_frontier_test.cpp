#include "tmrrt/ompl_frontier/rrt_frontier.h"

#include <atomic>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "test_maps.h"
#include "tmrrt/ompl_frontier/frontier_goal.h"
#include "tmrrt/ompl_frontier/state_space.h"

namespace tmrrt::ompl_frontier {
namespace {

namespace ob = ompl::base;
using map2d::Cell;
using map2d::Map2D;

const Eigen::Vector2d kStart(-0.75, 2.95);  // cell (2, 9) of testing::room()

/// Every point lies in an unknown cell of `m` (or outside it) next to a free cell.
void expectFrontierPoints(const Map2D& m, const std::vector<Eigen::Vector2d>& pts) {
  for (const auto& p : pts) {
    const auto c = m.worldToCellUnchecked(p.x(), p.y());
    EXPECT_EQ(m.get(c), Cell::Unknown) << p.transpose();
    bool free_neighbour = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) free_neighbour |= m.get(c.x + dx, c.y + dy) == Cell::Free;
    EXPECT_TRUE(free_neighbour) << p.transpose();
  }
}

TEST(RRTFrontier, FindsTheKnownFrontierOfASyntheticMap) {
  auto map = testing::room(30);
  RRTFrontier det(map);
  det.setSeed(42);
  det.setMaxFrontiers(0);
  det.setRange(0.5);
  det.setRobotPose(kStart);
  const auto pts = det.detect(3000);
  ASSERT_GT(pts.size(), 5u);
  expectFrontierPoints(*map, pts);
  for (const auto& p : pts) EXPECT_EQ(map->worldToCellUnchecked(p.x(), p.y()).x, 30);
  EXPECT_EQ(det.iterationCount(), 3000u);
  EXPECT_EQ(det.frontierCount(), pts.size());
  EXPECT_GT(det.treeSize(), 10u);
  EXPECT_GE(det.firstFrontierTime(), 0.);
  // The tree stays in free space.
  for (const auto& n : det.treeNodes())
    EXPECT_EQ(map->get(map->worldToCellUnchecked(n.x(), n.y())), Cell::Free);
  // max_frontiers stops the call.
  det.setMaxFrontiers(2);
  EXPECT_EQ(det.detect(100000).size(), 2u);
}

TEST(RRTFrontier, LocalModeReRootsAtTheRobotPoseAfterEachDetection) {
  auto map = testing::room(30);
  RRTFrontier det(map);
  det.setLocal(true);
  det.setSeed(3);
  det.setMaxFrontiers(1);
  det.setRobotPose(kStart);
  ASSERT_EQ(det.detect(100000).size(), 1u);
  EXPECT_EQ(det.treeSize(), 1u);
  ASSERT_TRUE(det.root().has_value());
  EXPECT_TRUE(det.root()->isApprox(kStart));
  const Eigen::Vector2d moved(1.55, 3.05);
  det.setRobotPose(moved);
  det.detect(5);  // grows from the old root until the next detection
  ASSERT_EQ(det.detect(100000).size(), 1u);
  EXPECT_EQ(det.treeSize(), 1u);
  EXPECT_TRUE(det.root()->isApprox(moved));
  // Global mode keeps its tree.
  RRTFrontier global(map);
  global.setSeed(3);
  global.setMaxFrontiers(0);
  global.setRobotPose(kStart);
  global.detect(2000);
  EXPECT_GT(global.treeSize(), 50u);
  EXPECT_TRUE(global.root()->isApprox(kStart));
}

TEST(RRTFrontier, SameSeedSameFrontiers) {
  auto map = testing::room(30);
  auto run = [&](std::uint_fast32_t seed, bool local) {
    RRTFrontier det(map);
    det.setSeed(seed);
    det.setLocal(local);
    det.setMaxFrontiers(0);
    det.setRobotPose(kStart);
    return det.detect(2000);
  };
  EXPECT_EQ(run(5, false), run(5, false));
  EXPECT_EQ(run(5, true), run(5, true));
  EXPECT_NE(run(5, false), run(6, false));
}

// The exact structures (grid, the default; GNAT; linear scan) grow the same tree for the same
// seed, also when the structure changes mid-run (the tree moves into the new one).
TEST(RRTFrontier, NearestNeighborStructuresGrowTheSameTree) {
  auto map = testing::room(30);
  auto run = [&](const std::string& first, const std::string& then) {
    RRTFrontier det(map);
    det.setSeed(4);
    det.setMaxFrontiers(0);
    det.setNearestNeighbors(first);
    det.setRobotPose(kStart);
    std::vector<Eigen::Vector2d> pts = det.detect(1500);
    det.setNearestNeighbors(then);
    for (const auto& p : det.detect(1500)) pts.push_back(p);
    for (const auto& p : det.treeNodes()) pts.push_back(p);
    return pts;
  };
  const auto grid = run("grid", "grid");
  EXPECT_GT(grid.size(), 100u);
  EXPECT_EQ(run("gnat", "gnat"), grid);
  EXPECT_EQ(run("linear", "grid"), grid);
  EXPECT_EQ(run("grid", "gnat"), grid);
  RRTFrontier det(map);
  EXPECT_EQ(det.getNearestNeighbors(), "grid");
  EXPECT_THROW(det.setNearestNeighbors("kdtree"), std::invalid_argument);
  EXPECT_TRUE(det.params().setParam("nearest_neighbors", "gnat"));  // the planner parameter
  EXPECT_EQ(det.getNearestNeighbors(), "gnat");
}

TEST(RRTFrontier, MapSwapUnderAGlobalDetectorKeepsTheTree) {
  auto before = testing::room(20);
  auto after = testing::room(30);  // explored further to the right
  RRTFrontier det(before);
  det.setSeed(11);
  det.setMaxFrontiers(0);
  det.setRobotPose(kStart);
  expectFrontierPoints(*before, det.detect(1500));
  const std::size_t size_before = det.treeSize();
  std::shared_ptr<const Map2D> held = before;
  before.reset();  // the detector keeps its snapshot alive
  det.setMap(after);
  const auto pts = det.detect(3000);
  EXPECT_GE(det.treeSize(), size_before);
  ASSERT_FALSE(pts.empty());
  expectFrontierPoints(*after, pts);
  EXPECT_EQ(det.map().get(), after.get());
  EXPECT_THROW(det.setMap(nullptr), std::invalid_argument);
}

TEST(RRTFrontier, MapSwapFromAnotherThreadWhileRunning) {
  auto a = testing::room(20);
  auto b = testing::room(30);
  RRTFrontier det(a);
  det.setSeed(12);
  det.setMaxFrontiers(0);
  det.setRobotPose(kStart);
  std::atomic<bool> done{false};
  std::thread swapper([&] {
    for (int i = 0; !done.load(); ++i) {
      det.setMap((i % 2) ? a : b);
      std::this_thread::yield();
    }
  });
  const auto pts = det.detect(20000);
  done = true;
  swapper.join();
  for (const auto& p : pts) {
    const auto c = a->worldToCellUnchecked(p.x(), p.y());
    EXPECT_TRUE(a->get(c) == Cell::Unknown || b->get(c) == Cell::Unknown);
  }
  EXPECT_FALSE(pts.empty());
}

TEST(RRTFrontier, SolvesAFrontierGoalWithAnExactValidPath) {
  std::shared_ptr<const Map2D> map = testing::room(30);
  auto si = makeSpaceInformation(map, *knownBox(*map));
  ompl::geometric::SimpleSetup ss(si);
  ob::ScopedState<> start(si);
  fromVector(kStart, start.get());
  ss.setStartState(start);
  auto goal = std::make_shared<FrontierGoal>(si, map, 0.2);
  goal->setSeed(1);
  ss.setGoal(goal);
  auto planner = std::make_shared<RRTFrontier>(si, map);
  planner->setSeed(9);
  planner->params().setParam("range", "0.5");
  EXPECT_DOUBLE_EQ(planner->getRange(), 0.5);
  EXPECT_THROW(planner->setRange(0.), std::invalid_argument);
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& path = ss.getSolutionPath();
  EXPECT_TRUE(path.check());
  EXPECT_TRUE(goal->isSatisfied(path.getState(path.getStateCount() - 1)));
  EXPECT_EQ(planner->takeFrontiers().size(), 1u);  // max_frontiers defaults to 1
  EXPECT_EQ(planner->takeFrontiers().size(), 0u);
  // PlannerData: tree vertices tag 0, the frontier vertex tag 1.
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  std::size_t tagged = 0;
  for (unsigned i = 0; i < data.numVertices(); ++i)
    tagged += data.getVertex(i).getTag() == RRTFrontier::kFrontierTag;
  EXPECT_EQ(tagged, 1u);
  EXPECT_EQ(data.numVertices(), planner->treeSize() + 1);
  EXPECT_EQ(data.numStartVertices(), 1u);
  // Progress properties as the benchmark reads them.
  EXPECT_EQ(planner->getPlannerProgressProperties().at("frontiers INTEGER")(), "1");
  // OMPL's RRTConnect can solve the same goal (it samples frontier cells).
  ss.clear();
  ss.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));
  EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(
      goal->isSatisfied(ss.getSolutionPath().getState(ss.getSolutionPath().getStateCount() - 1)));
}

TEST(FrontierGoal, DistanceAndSamples) {
  std::shared_ptr<const Map2D> map = testing::room(30);
  auto si = makeSpaceInformation(map, mapBox(*map));
  FrontierGoal goal(si, map, 0.2);
  EXPECT_EQ(goal.maxSampleCount(), 18u);  // column 29, rows 1..18
  ob::ScopedState<> s(si);
  for (int i = 0; i < 50; ++i) {
    goal.sampleGoal(s.get());
    EXPECT_TRUE(goal.isSatisfied(s.get()));
    EXPECT_TRUE(si->isValid(s.get()));
  }
  fromVector(map->cellToWorld(25, 10), s.get());
  EXPECT_NEAR(goal.distanceGoal(s.get()), 0.5, 1e-6);
  EXPECT_FALSE(goal.isSatisfied(s.get()));
  fromVector(map->cellToWorld(28, 10), s.get());
  EXPECT_TRUE(goal.isSatisfied(s.get()));
  EXPECT_THROW(FrontierGoal(si, map, 0.1), std::invalid_argument);  // < sqrt(2) cells
}

}  // namespace
}  // namespace tmrrt::ompl_frontier
