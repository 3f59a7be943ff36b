// The published costmap in costmap_2d's values: -1 unknown, 0 free, 1-98 inflation decaying with
// the distance, 99 inscribed, 100 lethal.
#include <gtest/gtest.h>

#include "tmrrt/plugins/sim/costmap_grid.h"

using tmrrt::map2d::Cell;
using tmrrt::plugins::sim::costmapGrid;
using tmrrt::plugins::sim::CostmapValueParams;
using tmrrt::plugins::sim::inflationValue;

TEST(CostmapValues, InflationFollowsCostmap2dsCurve) {
  const CostmapValueParams p;  // inscribed 0.22 m, inflation 0.5 m, scaling 10 / m
  EXPECT_EQ(inflationValue(0., p), 100);
  EXPECT_EQ(inflationValue(0.1, p), 99);
  EXPECT_EQ(inflationValue(0.22, p), 99);
  // Just beyond the inscribed radius: cost 252 exp(-0.1) = 228 -> 1 + 97 * 227 / 251 = 88.
  EXPECT_EQ(inflationValue(0.23, p), 88);
  EXPECT_GT(inflationValue(0.3, p), inflationValue(0.4, p));
  EXPECT_GE(inflationValue(0.5, p), 1);
  EXPECT_EQ(inflationValue(0.51, p), 0);
  for (double d = 0.221; d <= 0.5; d += 0.01) {
    EXPECT_GE(inflationValue(d, p), 1) << d;
    EXPECT_LE(inflationValue(d, p), 98) << d;
  }
}

TEST(CostmapValues, GridHasUnknownFreeInflationInscribedAndLethal) {
  tmrrt::map2d::GridInfo info;
  info.width = 80;
  info.height = 40;
  info.resolution = 0.05;
  info.origin_x = -1.;
  info.origin_y = 2.;
  tmrrt::sim::NavigatorParams nav;  // planning cells of 2 x 2 map cells (0.1 m)
  tmrrt::sim::Costmap cm(info, nav, 0.22);
  std::vector<std::int8_t> states(static_cast<std::size_t>(info.width) * info.height,
                                  static_cast<std::int8_t>(Cell::Unknown));
  std::vector<tmrrt::sim::CellChange> changes;
  // Known free: the left half; one occupied map cell at (10, 20).
  for (int y = 0; y < info.height; ++y)
    for (int x = 0; x < 40; ++x) {
      const Cell c = x == 10 && y == 20 ? Cell::Occupied : Cell::Free;
      states[static_cast<std::size_t>(y) * info.width + x] = static_cast<std::int8_t>(c);
      changes.push_back({y * info.width + x, Cell::Unknown, c});
    }
  cm.apply(changes);
  cm.refresh();
  const auto g = costmapGrid(cm, states, CostmapValueParams{}, "r/map", ros::Time(1.));
  ASSERT_EQ(g.info.width, 40u);
  ASSERT_EQ(g.info.height, 20u);
  EXPECT_FLOAT_EQ(g.info.resolution, 0.1f);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, -1.);
  EXPECT_EQ(g.header.frame_id, "r/map");
  const auto at = [&](int px, int py) { return g.data[static_cast<std::size_t>(py) * 40 + px]; };
  EXPECT_EQ(at(5, 10), 100);  // the occupied cell's planning cell
  EXPECT_EQ(at(6, 10), 99);   // 0.1 m away: inscribed
  EXPECT_EQ(at(8, 10), 44);   // 0.3 m: 252 exp(-0.8) = 113 -> 1 + 97 * 112 / 251
  EXPECT_EQ(at(9, 10), 16);   // 0.4 m: 252 exp(-1.8) = 41 -> 1 + 97 * 40 / 251
  EXPECT_EQ(at(15, 10), 0);   // 1 m away: free
  EXPECT_EQ(at(30, 10), -1);  // the unknown right half
  for (const auto v : g.data) EXPECT_TRUE(v >= -1 && v <= 100);
}
