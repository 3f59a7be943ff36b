#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "test_worlds.h"
#include "tmrrt/sim/frontier_explorer.h"
#include "tmrrt/sim/scenario.h"
#include "tmrrt/sim/simulation.h"

using namespace tmrrt::sim;

namespace {
Scenario mapA(std::size_t robots, SimConfig base = {}) {
  base.cache_dir = std::string(TMRRT_BINARY_DIR) + "/cache";
  return makeScenario("map_a", std::string(TMRRT_SOURCE_DIR) + "/maps", robots, "close", base);
}
void expectNoOverlap(const Simulation& sim) {
  const double r = sim.config().robot.radius;
  for (std::size_t i = 0; i < sim.robotCount(); ++i) {
    const auto& a = sim.robot(i).truth;
    ASSERT_FALSE(sim.world().discCollides(a.x, a.y, r))
        << "robot " << i << " in a wall at t = " << sim.time();
    for (std::size_t j = i + 1; j < sim.robotCount(); ++j) {
      const auto& b = sim.robot(j).truth;
      ASSERT_GE(std::hypot(a.x - b.x, a.y - b.y), 2 * r)
          << "robots " << i << ", " << j << " at t = " << sim.time();
    }
  }
}
}  // namespace

TEST(Simulation, RobotsNeverOverlapWallsOrEachOther) {
  Scenario sc = mapA(3);
  Simulation sim(sc.world, sc.config, 5);
  NearestFrontierExplorer explorer(sim.interface());
  const double vmax = sim.config().robot.max_linear * sim.config().step;
  while (sim.time() < 90.) {
    explorer.update();
    std::vector<Pose2D> before;
    for (std::size_t i = 0; i < sim.robotCount(); ++i) before.push_back(sim.robot(i).truth);
    sim.step();
    expectNoOverlap(sim);
    for (std::size_t i = 0; i < sim.robotCount(); ++i) {
      const auto& p = sim.robot(i).truth;
      ASSERT_LE(std::hypot(p.x - before[i].x, p.y - before[i].y), vmax + 1e-12);
    }
  }
  EXPECT_GT(sim.metrics().coverage, 0.5);
}

TEST(Simulation, ThoroughScanOfARoomReachesFullCoverage) {
  // 5 x 4 m room with a 0.5 m pillar; the start yaw 1.5708 is pi/2 to 4e-6 rad, as start files
  // print it. Everything free is seen robustly; the opening (0.30 m, as the cleanup) takes the
  // four room corners' triangles of 21 cells each off the explorable area. A thorough scan must
  // mark >= 99.5 % of it free:
  // the nearest-frontier picker explores, then the robot drives once around the pillar (the picker
  // alone leaves part of the pillar's shadow unseen or not, depending on where it happens to stop:
  // 98.1 - 99.9 % for start shifts of 2 cm).
  test::Builder b(104, 84);
  b.room(2, 2, 102, 82).fill(50, 40, 60, 50, tmrrt::map2d::Cell::Occupied);
  SimConfig c;
  c.starts = {{1.0, 1.0, 1.5708}};
  c.time_cap = 300.;
  Simulation sim(b.world(), c);
  EXPECT_EQ(sim.observability().seen_count, 100u * 80u - 100u);
  EXPECT_EQ(sim.observability().count, 100u * 80u - 100u - 4u * 21u);
  NearestFrontierExplorer explorer(sim.interface());
  while (!sim.capReached() && !explorer.done()) {
    explorer.update();
    sim.step();
  }
  auto& io = sim.interface();
  const Pose2D to_map = inverse(c.starts[0]);
  for (const auto& [x, y] :
       {std::pair{1.75, 2.25}, {2.75, 3.25}, {3.75, 2.25}, {2.75, 1.25}}) {  // world [m]
    ASSERT_TRUE(io.sendGoal(0, compose(to_map, {x, y, 0.})));
    do sim.step();
    while (tmrrt::assigner::isBusy(io.goalStatus(0).status) && !sim.capReached());
    EXPECT_EQ(io.goalStatus(0).status, GoalStatus::Succeeded) << "tour point " << x << ", " << y;
  }
  for (int k = 0; k < 200; ++k) sim.step();  // let the last scans in
  EXPECT_GE(sim.metrics().coverage, 0.995);
  EXPECT_GT(sim.t99(), 0.);
}

TEST(Simulation, RoomSeenWholeFromTheStartIsCoveredAtTimeZero) {
  // 5.6 x 4 m room, robot in the middle at a cell centre (its map grid is half a cell off the
  // truth's). Its far corners are 3.44 m away, where neighbouring beams are 1.2 cells apart.
  test::Builder b(116, 84);
  b.room(2, 2, 114, 82);
  SimConfig c;
  c.starts = {{2.925, 2.125, 0.3}};
  c.time_cap = 10.;
  Simulation sim(b.world(), c);
  EXPECT_DOUBLE_EQ(sim.metrics().lower_bound, 0.);
  EXPECT_GE(sim.metrics().coverage, 0.99);
  EXPECT_DOUBLE_EQ(sim.t99(), 0.);
}

TEST(Simulation, CoverageCountsWhatTheBeamsSweptWhereverTheMapPutsIt) {
  // A room with a staircase wall (a wall at 1:3, as a slightly turned SLAM map draws it) explored
  // by a robot whose map grid is half a cell off the truth's and whose localisation drifts fast:
  // its map puts walls and free cells a few cells off, yet coverage counts what its beams swept.
  test::Builder b(104, 84);
  b.room(2, 2, 102, 82);
  for (int x = 30; x < 90; ++x)
    b.fill(x, 50 + (x - 30) / 3, x + 1, 52 + (x - 30) / 3, tmrrt::map2d::Cell::Occupied);
  SimConfig c;
  c.starts = {{1.025, 1.025, 0.}};
  c.time_cap = 120.;
  c.localisation_noise.enabled = true;
  c.localisation_noise.xy_std_per_m = 0.05;
  c.localisation_noise.yaw_std_per_m = 0.02;
  Simulation sim(b.world(), c, 3);
  auto& io = sim.interface();
  const Pose2D to_map = inverse(c.starts[0]);
  for (const auto& [x, y] :
       {std::pair{1.0, 3.5}, {4.5, 3.5}, {4.5, 1.0}, {1.0, 1.0}}) {  // world [m]
    ASSERT_TRUE(io.sendGoal(0, compose(to_map, {x, y, 0.})));
    do sim.step();
    while (tmrrt::assigner::isBusy(io.goalStatus(0).status) && !sim.capReached());
  }
  for (int k = 0; k < 40; ++k) sim.step();
  const Pose2D drift = sim.robot(0).drift_error;
  EXPECT_GT(std::hypot(drift.x, drift.y) + 3.5 * std::abs(drift.yaw), 0.1);  // [m] at full range
  EXPECT_GE(sim.metrics().coverage, 0.99);
}

TEST(Simulation, HeadOnRobotsWaitInsteadOfPassingThrough) {
  // Corridor 6 x 0.6 m: two robots swap ends; they can never pass, so they must stop.
  test::Builder b(140, 40);
  b.room(10, 14, 130, 26);
  SimConfig c;
  c.starts = {{1.0, 1.0, 0.}, {6.0, 1.0, M_PI}};
  Simulation sim(b.world(), c);
  auto& io = sim.interface();
  io.sendGoal(0, {5.0, 0., 0.});
  io.sendGoal(1, {5.0, 0., 0.});  // robot 1's frame points west
  for (int k = 0; k < 1200; ++k) {
    sim.step();
    expectNoOverlap(sim);
  }
  EXPECT_NE(io.goalStatus(0).status, tmrrt::assigner::GoalStatus::Succeeded);
}

TEST(Simulation, SameSeedSameEpisodeBitForBit) {
  SimConfig base;
  base.lidar.range_noise_std = 0.01;
  base.localisation_noise.enabled = true;
  auto run = [&](std::uint64_t seed) {
    Scenario sc = mapA(2, base);
    auto sim = std::make_unique<Simulation>(sc.world, sc.config, seed);
    NearestFrontierExplorer explorer(sim->interface());
    while (sim->time() < 40.) {
      explorer.update();
      sim->step();
    }
    return sim;
  };
  auto a = run(11), b = run(11), c = run(12);
  for (std::size_t i = 0; i < a->robotCount(); ++i) {
    EXPECT_EQ(std::memcmp(&a->robot(i).truth, &b->robot(i).truth, sizeof(Pose2D)), 0);
    EXPECT_EQ(a->robot(i).mapper.states(), b->robot(i).mapper.states());
    EXPECT_EQ(a->robot(i).distance, b->robot(i).distance);
  }
  EXPECT_EQ(a->metrics().toJson(true), b->metrics().toJson(true));
  EXPECT_NE(a->robot(0).mapper.states(), c->robot(0).mapper.states());
}

TEST(Simulation, InterfaceFramesAndCoverage) {
  Scenario sc = mapA(3);
  Simulation sim(sc.world, sc.config);
  auto& io = sim.interface();
  ASSERT_EQ(io.robotCount(), 3u);
  EXPECT_EQ(io.robotName(0), "robot_1");
  const auto init = io.initialPose(1);
  ASSERT_TRUE(init.has_value());
  EXPECT_DOUBLE_EQ(init->x, sc.config.starts[1].x);
  const auto p = io.pose(1)->pose;  // map frame: at the origin
  EXPECT_NEAR(p.x, 0., 1e-12);
  EXPECT_NEAR(p.y, 0., 1e-12);
  const auto snap = io.map(0);
  ASSERT_TRUE(snap.map);
  EXPECT_GT(snap.map->count(tmrrt::map2d::Cell::Free), 1000u);
  const auto m = sim.metrics();
  EXPECT_GT(m.coverage, 0.05);
  EXPECT_LT(m.coverage, 0.6);
  EXPECT_GT(m.lower_bound, 5.);
  // Overlap: the robots' own coverages over the union, minus one; never negative (the sum of the
  // own coverages alone, minus one, is -0.47 here).
  const double own = m.robot_coverage[0] + m.robot_coverage[1] + m.robot_coverage[2];
  EXPECT_NEAR(m.overlap, own / m.coverage - 1., 1e-12);
  EXPECT_GE(m.overlap, 0.);
  EXPECT_LT(own - 1., 0.);
  EXPECT_THROW(io.pose(3), std::out_of_range);
  sim.countGoalTimeout(2);
  sim.markDone();
  EXPECT_EQ(sim.metrics().goals_timed_out, 1u);
  EXPECT_DOUBLE_EQ(sim.metrics().done_time, 0.);
  const std::string png = std::string(TMRRT_BINARY_DIR) + "/test_sim_render.png";
  sim.render(png);
  EXPECT_TRUE(std::filesystem::exists(png));
}

// mapping.filter_robots: another robot in sight is avoided by the planner but not written into the
// map (otherwise a robot stays in the others' maps where it stood, and two robots can lock each
// other in for good); off, it is mapped as an obstacle.
TEST(Simulation, RobotsInSightAreAvoidedButNotMapped) {
  test::Builder b(120, 60);
  b.room(10, 10, 110, 50);  // free x in [0.5, 5.5), y in [0.5, 2.5)
  for (bool filter : {true, false}) {
    SCOPED_TRACE(filter ? "filter_robots" : "no filter");
    SimConfig c;
    c.starts = {{1.0, 1.5, 0.}, {3.0, 1.5, M_PI}};
    c.mapping.filter_robots = filter;
    Simulation sim(b.world(), c);
    sim.runFor(2.);
    const auto& m = sim.robot(0).mapper;
    const auto& info = m.info();
    // Robot 1's centre, 2 m ahead of robot 0, in robot 0's map frame; its near side 0.22 m closer.
    auto state = [&](double x) {
      const int ix = static_cast<int>(std::floor((x - info.origin_x) / info.resolution));
      const int iy = static_cast<int>(std::floor((0. - info.origin_y) / info.resolution));
      return m.state(iy * info.width + ix);
    };
    EXPECT_EQ(state(2.0 - 0.23) == tmrrt::map2d::Cell::Occupied, !filter);
    EXPECT_EQ(state(1.5), tmrrt::map2d::Cell::Free);  // between the two robots
  }
}
