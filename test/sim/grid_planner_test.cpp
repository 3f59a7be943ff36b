// GridPlanner: the target-side proof of unreachability gives the plain search's answers (paths,
// substitutes, failures) with far fewer expansions when the target is in a small pocket.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "tmrrt/sim/grid_planner.h"

using namespace tmrrt::sim;
using tmrrt::map2d::Cell;

namespace {
/// A costmap of w x h cells at 0.1 m, planned 1:1; only an occupied cell itself is lethal, cells
/// within 0.25 m of one cost the caution extra, unknown cells the unknown extra.
struct Grid {
  Grid(int w, int h) : w(w), h(h), cells(static_cast<std::size_t>(w) * h, Cell::Free) {}
  void set(int x, int y, Cell c) { cells[static_cast<std::size_t>(y) * w + x] = c; }
  /// The outline of the rectangle [x0, x1] x [y0, y1] made occupied.
  void ring(int x0, int y0, int x1, int y1) {
    for (int x = x0; x <= x1; ++x) set(x, y0, Cell::Occupied), set(x, y1, Cell::Occupied);
    for (int y = y0; y <= y1; ++y) set(x0, y, Cell::Occupied), set(x1, y, Cell::Occupied);
  }
  Costmap costmap() const {
    tmrrt::map2d::GridInfo info;
    info.width = w;
    info.height = h;
    info.resolution = 0.1;
    NavigatorParams nav;
    nav.plan_downsample = 1;
    nav.inflation_margin = 0.;
    nav.caution_radius = 0.25;
    Costmap cm(info, nav, 0.04);
    std::vector<CellChange> changes;
    for (std::size_t i = 0; i < cells.size(); ++i)
      changes.push_back({static_cast<int>(i), Cell::Unknown, cells[i]});
    cm.apply(changes);
    cm.refresh();
    return cm;
  }
  int w, h;
  std::vector<Cell> cells;
};
}  // namespace

TEST(GridPlanner, ProvesAGoalInASmallPocketUnreachableFromItsSide) {
  Grid g(200, 200);
  g.ring(150, 150, 160, 160);  // a sealed 9 x 9 pocket
  const Costmap cm = g.costmap();
  const int start = 20 * 200 + 20, goal = 155 * 200 + 155;
  GridPlanner with, without;
  without.setProofs(false);
  std::vector<int> p1, p2;
  EXPECT_FALSE(with.plan(cm, start, goal, p1));
  EXPECT_FALSE(without.plan(cm, start, goal, p2));
  // The plain search closes the start's whole component (40,000 - 121 cells); the proof stops
  // once the pocket's 81 cells are flooded.
  EXPECT_EQ(without.expanded(), 200u * 200u - 121u);
  EXPECT_LT(with.expanded(), GridPlanner::kProofStart + GridPlanner::kProofRatio * 200u);
  EXPECT_TRUE(p1.empty());
}

TEST(GridPlanner, SubstituteOfAPocketGoalIsThePlainSearchsOne) {
  Grid g(200, 200);
  g.ring(150, 150, 160, 160);
  const Costmap cm = g.costmap();
  const int start = 20 * 200 + 20, goal = 152 * 200 + 151;  // 2 cells inside the pocket's west wall
  GridPlanner with, without;
  without.setProofs(false);
  std::vector<int> p1, p2;
  ASSERT_TRUE(without.plan(cm, start, goal, p2, 4.));
  ASSERT_TRUE(with.plan(cm, start, goal, p1, 4.));
  EXPECT_EQ(p1, p2);
  EXPECT_NE(p1.back(), goal);
  EXPECT_LT(with.expanded(), without.expanded() / 4);
  // A lethal goal (the pocket's wall) too.
  const int wall = 150 * 200 + 155;
  ASSERT_TRUE(without.plan(cm, start, wall, p2, 3.));
  ASSERT_TRUE(with.plan(cm, start, wall, p1, 3.));
  EXPECT_EQ(p1, p2);
}

TEST(GridPlanner, SameAnswersAsThePlainSearchOnRandomMaps) {
  // Random walls, pockets and unknown patches; random starts and goals (lethal ones too), with
  // and without plan_tolerance: the same success, the same path, and on failure the same answer
  // to the navigator's pocket test (fewer than 400 cells expanded).
  std::mt19937 rng(7);
  int proven = 0;
  for (int map = 0; map < 12; ++map) {
    Grid g(90, 70);
    std::uniform_int_distribution<int> ux(0, g.w - 1), uy(0, g.h - 1), usize(3, 14);
    for (int k = 0; k < 25; ++k) {
      const int x = ux(rng), y = uy(rng), s = usize(rng);
      if (x + s < g.w && y + s < g.h) g.ring(x, y, x + s, y + s);
    }
    for (int k = 0; k < 8; ++k) {
      const int x = ux(rng), y = uy(rng);
      for (int yy = y; yy < std::min(g.h, y + 6); ++yy)
        for (int xx = x; xx < std::min(g.w, x + 6); ++xx)
          if (g.cells[static_cast<std::size_t>(yy) * g.w + xx] == Cell::Free)
            g.set(xx, yy, Cell::Unknown);
    }
    for (int k = 0; k < 300; ++k) g.set(ux(rng), uy(rng), Cell::Occupied);
    const Costmap cm = g.costmap();
    GridPlanner with, without;
    without.setProofs(false);
    std::uniform_int_distribution<int> ucell(0, g.w * g.h - 1);
    for (int q = 0; q < 60; ++q) {
      const int start = ucell(rng), goal = ucell(rng);
      const double tolerance = q % 3 == 0 ? 0. : (q % 3 == 1 ? 5. : 2.5);
      std::vector<int> p1, p2;
      const bool ok1 = with.plan(cm, start, goal, p1, tolerance);
      const bool ok2 = without.plan(cm, start, goal, p2, tolerance);
      ASSERT_EQ(ok1, ok2) << "map " << map << " start " << start << " goal " << goal;
      ASSERT_EQ(p1, p2) << "map " << map << " start " << start << " goal " << goal;
      if (!ok1) {
        EXPECT_EQ(with.expanded() < 400, without.expanded() < 400);
      }
      if (with.expanded() < without.expanded()) ++proven;
    }
  }
  EXPECT_GT(proven, 20);  // the proof did work in this test
}

TEST(GridPlanner, ReusesItsPathFromAPathCellWhileTheCostsItReadAreUnchanged) {
  Grid g(120, 80);
  g.ring(40, 10, 60, 70);  // a walled block between start and goal
  for (int y = 20; y < 40; ++y)
    for (int x = 80; x < 100; ++x) g.set(x, y, Cell::Unknown);
  Costmap cm = g.costmap();
  const int start = 40 * 120 + 10, goal = 30 * 120 + 110;
  GridPlanner planner, plain;
  plain.setReuse(false);
  std::vector<int> path, ref, rest;
  ASSERT_TRUE(planner.plan(cm, start, goal, path));
  EXPECT_EQ(planner.reused(), 0u);
  // From a cell along the path: the rest of it, without a search.
  const int along = path[path.size() / 3];
  ASSERT_TRUE(planner.plan(cm, along, goal, rest));
  EXPECT_EQ(planner.reused(), 1u);
  EXPECT_EQ(planner.expanded(), 0u);
  ASSERT_TRUE(plain.plan(cm, along, goal, ref));
  EXPECT_EQ(rest, ref);
  EXPECT_EQ(rest, std::vector<int>(path.begin() + static_cast<std::ptrdiff_t>(path.size() / 3),
                                   path.end()));
  // A cell off the path, or another goal: searched.
  ASSERT_TRUE(planner.plan(cm, 70 * 120 + 10, goal, rest));
  EXPECT_EQ(planner.reused(), 1u);
  // A change far from the search (a wall in the unexplored corner): still reused.
  ASSERT_TRUE(planner.plan(cm, start, goal, path));
  cm.apply({{79 * 120 + 119, Cell::Free, Cell::Occupied}});
  cm.refresh();
  ASSERT_TRUE(planner.plan(cm, path[5], goal, rest));
  EXPECT_EQ(planner.reused(), 2u);
  // A change on the path: searched again, the plain search's answer.
  const int blocked = path[path.size() / 2];
  cm.apply({{blocked, Cell::Free, Cell::Occupied}});
  cm.refresh();
  ASSERT_TRUE(planner.plan(cm, path[5], goal, rest));
  EXPECT_EQ(planner.reused(), 2u);
  EXPECT_GT(planner.expanded(), 0u);
  ASSERT_TRUE(plain.plan(cm, path[5], goal, ref));
  EXPECT_EQ(rest, ref);
  EXPECT_EQ(std::find(rest.begin(), rest.end(), blocked), rest.end());
}

TEST(GridPlanner, RobotsFollowingTheirPathsGetThePlainSearchsPaths) {
  // Walk along the planned paths on random maps, changing random cells between the plans (some on
  // the path, some near it, some far): every plan is the plain search's (no proof, no reuse).
  std::mt19937 rng(11);
  std::size_t reused = 0, plans = 0;
  for (int map = 0; map < 8; ++map) {
    Grid g(80, 60);
    std::uniform_int_distribution<int> ux(0, g.w - 1), uy(0, g.h - 1), usize(3, 12);
    for (int k = 0; k < 15; ++k) {
      const int x = ux(rng), y = uy(rng), s = usize(rng);
      if (x + s < g.w && y + s < g.h) g.ring(x, y, x + s, y + s);
    }
    for (int k = 0; k < 150; ++k) g.set(ux(rng), uy(rng), Cell::Occupied);
    for (int k = 0; k < 400; ++k) g.set(ux(rng), uy(rng), Cell::Unknown);
    Costmap cm = g.costmap();
    std::vector<Cell> state = g.cells;
    GridPlanner planner, plain;
    plain.setProofs(false);
    plain.setReuse(false);
    std::uniform_int_distribution<int> ucell(0, g.w * g.h - 1), ucoin(0, 9);
    for (int walk = 0; walk < 25; ++walk) {
      int s = ucell(rng);
      const int goal = ucell(rng);
      const double tolerance = walk % 2 ? 3. : 0.;
      std::vector<int> path, ref;
      for (int step = 0; step < 12; ++step) {
        const bool ok = planner.plan(cm, s, goal, path, tolerance);
        const bool ok_ref = plain.plan(cm, s, goal, ref, tolerance);
        ++plans;
        ASSERT_EQ(ok, ok_ref) << "map " << map << " walk " << walk << " step " << step;
        ASSERT_EQ(path, ref) << "map " << map << " walk " << walk << " step " << step;
        if (!ok || path.size() < 2) break;
        s = path[std::min(path.size() - 1, std::size_t{3})];
        const int coin = ucoin(rng);
        if (coin < 5) continue;  // nothing changed
        // Change a cell: one of the path's, one within 2 cells of it (walls next to it opened), or
        // anywhere; unknown cells become free (cheaper), free ones unknown or occupied.
        int c = ucell(rng);
        if (coin < 7) {
          c = path[path.size() / 2];
        } else if (coin < 9) {
          std::uniform_int_distribution<int> uoff(-2, 2);
          const int p = path[path.size() / 2];
          const int x = std::clamp(p % g.w + uoff(rng), 0, g.w - 1),
                    y = std::clamp(p / g.w + uoff(rng), 0, g.h - 1);
          c = y * g.w + x;
        }
        const Cell before = state[static_cast<std::size_t>(c)];
        const Cell after =
            before != Cell::Free ? Cell::Free : (coin % 2 ? Cell::Unknown : Cell::Occupied);
        state[static_cast<std::size_t>(c)] = after;
        cm.apply({{c, before, after}});
        cm.refresh();
      }
    }
    reused += planner.reused();
  }
  EXPECT_GT(reused, plans / 10);  // the reuse did work in this test
}

TEST(Costmap, TemporaryObstaclesPushedAgainFollowTheMap) {
  // The raised costs of a disc are kept between pushes of the same discs; a map change under a
  // disc (a free cell in its caution band becoming unknown) must show in the next push.
  Grid g(60, 60);
  Costmap cm = g.costmap();
  const std::vector<Eigen::Vector2d> robots = {{3.0, 3.0}};
  const int band = 30 * 60 + 34;  // 0.45 m from the centre: beyond 0.3 + 0.04, within 0.3 + 0.25
  ASSERT_EQ(cm.planCost(band), 1.f);
  cm.pushTemporaryObstacles(robots, 0.3);
  const float raised = cm.planCost(band);
  const std::vector<float> first(cm.planCosts(), cm.planCosts() + 60 * 60);
  cm.popTemporaryObstacles();
  EXPECT_EQ(cm.planCost(band), 1.f);
  cm.pushTemporaryObstacles(robots, 0.3);
  EXPECT_EQ(std::vector<float>(cm.planCosts(), cm.planCosts() + 60 * 60), first);
  cm.popTemporaryObstacles();
  EXPECT_EQ(raised, 1.f + 4.f);  // the caution extra
  cm.apply({{band, Cell::Free, Cell::Unknown}});
  cm.refresh();
  EXPECT_EQ(cm.planCost(band), 2.f);
  cm.pushTemporaryObstacles(robots, 0.3);
  EXPECT_EQ(cm.planCost(band), 1.f + 4.f + 1.f);  // caution and unknown
  cm.popTemporaryObstacles();
  // Another disc: computed for it.
  cm.pushTemporaryObstacles({{3.3, 3.0}}, 0.3);
  EXPECT_GE(cm.planCost(band), Costmap::kLethal);
  cm.popTemporaryObstacles();
  EXPECT_EQ(cm.planCost(band), 2.f);
}
