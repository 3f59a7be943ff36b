// A toy closed-loop episode: filter + strategy + termination on a small world, with robots that
// drive straight to their goals and see every cell within 2 m. Checks that each strategy drives the
// decision logic to full coverage and a "done" (no stuck loop, no churn that stops progress).
#include <gtest/gtest.h>

#include <random>

#include "test_util.h"
#include "tmrrt/assigner/frontier_filter.h"
#include "tmrrt/assigner/strategy_registry.h"
#include "tmrrt/assigner/termination.h"

namespace tmrrt::assigner {
namespace {

using test::Cell;
using test::fillRect;
using V = Eigen::Vector2d;

struct EpisodeResult {
  bool done{false};
  double time{0.};      ///< [s]
  double coverage{0.};  ///< known cells / world cells
  std::size_t goals{0};
};

EpisodeResult runEpisode(const std::string& strategy, unsigned seed) {
  // 12 x 10 m world at 0.1 m: outer walls and two inner walls with doors.
  auto truth = test::makeMap(120, 100, 0.1, Cell::Free);
  fillRect(*truth, 0., 0., 12., 0.1, Cell::Occupied);
  fillRect(*truth, 0., 9.9, 12., 10., Cell::Occupied);
  fillRect(*truth, 0., 0., 0.1, 10., Cell::Occupied);
  fillRect(*truth, 11.9, 0., 12., 10., Cell::Occupied);
  fillRect(*truth, 4., 0., 4.1, 7., Cell::Occupied);
  fillRect(*truth, 8., 3., 8.1, 10., Cell::Occupied);
  auto known = test::makeMap(120, 100, 0.1, Cell::Unknown);

  ExplorationParams params;
  params.strategy = strategy;
  params.tmrrt.duration_min_distance = 1.0;
  auto s = makeStrategy(params);
  FrontierFilter filter(params);
  Termination term(params.settle_time);
  std::mt19937 rng(seed);

  AssignmentInput in;
  in.rng = &rng;
  in.robots = {test::idleRobot(1.0, 1.0), test::idleRobot(1.5, 1.0), test::idleRobot(2.0, 1.0)};
  const double dt = 1. / params.cycle_rate;  // [s]
  const double speed = 0.26;                 // [m/s]
  EpisodeResult res;
  for (int cycle = 0; cycle < 20 * 900; ++cycle) {
    in.now = cycle * dt;
    // sense: every cell within 2 m
    for (const auto& r : in.robots) {
      const auto c = known->worldToCellUnchecked(r.pose.x, r.pose.y);
      for (int dy = -20; dy <= 20; ++dy) {
        for (int dx = -20; dx <= 20; ++dx) {
          if (dx * dx + dy * dy > 400 || !known->inBounds(c.x + dx, c.y + dy)) continue;
          const Cell t = truth->cellUnchecked(c.x + dx, c.y + dy);
          if (known->cellUnchecked(c.x + dx, c.y + dy) != t) known->set(c.x + dx, c.y + dy, t);
        }
      }
    }
    // detect at 5 Hz: up to 30 random frontier cells (a stand-in for the RRT detectors)
    std::vector<V> points;
    std::vector<V> candidates;
    for (int y = 0; cycle % 4 == 0 && y < known->height(); ++y) {
      for (int x = 0; x < known->width(); ++x) {
        if (known->cellUnchecked(x, y) != Cell::Unknown) continue;
        if (known->get(x + 1, y) == Cell::Free || known->get(x - 1, y) == Cell::Free ||
            known->get(x, y + 1) == Cell::Free || known->get(x, y - 1) == Cell::Free) {
          candidates.push_back(known->cellToWorld(x, y));
        }
      }
    }
    for (int k = 0; k < 30 && !candidates.empty(); ++k) {
      points.push_back(
          candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)]);
    }
    if (!in.map || in.map->revision() != known->revision()) {
      in.map = std::make_shared<const map2d::Map2D>(*known);  // a snapshot, as the merger gives
    }
    in.frontiers = filter.update(points, *in.map, in.now, in.invalid);
    const auto decisions = s->step(in);
    for (const auto& d : decisions) {
      if (d.type == Decision::Type::SendGoal) {
        ++res.goals;
        in.robots[d.robot].status = GoalStatus::Active;
        in.robots[d.robot].status_stamp = in.now;
      }
    }
    // drive straight to the goal; SUCCEEDED within 0.2 m
    for (auto& r : in.robots) {
      if (!r.has_goal || r.status != GoalStatus::Active) continue;
      const V to = r.goal - r.position();
      if (to.norm() < 0.2) {
        r.status = GoalStatus::Succeeded;
        r.status_stamp = in.now;
        continue;
      }
      const V step = to.normalized() * std::min(to.norm(), speed * dt);
      r.pose.x += step.x();
      r.pose.y += step.y();
    }
    const std::size_t remaining = s->openFrontiers(in);
    if (term.update(in.now, remaining)) {
      res.done = true;
      res.time = in.now;
      break;
    }
  }
  std::size_t hit = 0;
  for (int y = 0; y < truth->height(); ++y) {
    for (int x = 0; x < truth->width(); ++x) hit += known->cellUnchecked(x, y) != Cell::Unknown;
  }
  res.coverage = static_cast<double>(hit) / (truth->width() * truth->height());
  return res;
}

class Episode : public ::testing::TestWithParam<std::string> {};

TEST_P(Episode, ExploresTheToyWorldAndStops) {
  const EpisodeResult r = runEpisode(GetParam(), 3);
  EXPECT_TRUE(r.done) << GetParam();
  EXPECT_GE(r.coverage, 0.99) << GetParam() << " t = " << r.time << " goals = " << r.goals;
  std::cout << "[ episode  ] " << GetParam() << ": done " << r.done << " at " << r.time
            << " s, coverage " << r.coverage << ", goals " << r.goals << "\n";
}

TEST(EpisodeDeterminism, SameSeedSameEpisode) {
  const EpisodeResult a = runEpisode("tmrrt", 5);
  const EpisodeResult b = runEpisode("tmrrt", 5);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.goals, b.goals);
  EXPECT_EQ(a.coverage, b.coverage);
}

INSTANTIATE_TEST_SUITE_P(Strategies, Episode,
                         ::testing::Values("tmrrt", "rrt", "greedy", "utility"));

}  // namespace
}  // namespace tmrrt::assigner
