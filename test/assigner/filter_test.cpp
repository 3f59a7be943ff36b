// Mean shift, the map queries and the frontier filter.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_util.h"
#include "tmrrt/assigner/frontier_filter.h"
#include "tmrrt/assigner/map_queries.h"
#include "tmrrt/assigner/mean_shift.h"

namespace tmrrt::assigner {
namespace {

using test::Cell;
using test::fillRect;
using test::makeMap;
using V = Eigen::Vector2d;

TEST(MeanShift, MergesNearbyPointsAndSeparatesFarOnes) {
  const std::vector<V> pts{{0., 0.}, {0.1, 0.}, {0.05, 0.08}, {2., 2.}, {2.1, 2.}};
  const auto cl = meanShift(pts, 0.3);
  ASSERT_EQ(cl.size(), 2u);
  EXPECT_EQ(cl[0].support, 3u);
  EXPECT_NEAR(cl[0].centre.x(), 0.05, 1e-9);
  EXPECT_NEAR(cl[0].centre.y(), 0.08 / 3., 1e-9);
  EXPECT_EQ(cl[1].support, 2u);
  EXPECT_NEAR(cl[1].centre.x(), 2.05, 1e-9);
  EXPECT_NEAR(cl[1].centre.y(), 2.0, 1e-9);
}

TEST(MeanShift, PointsFartherThanTheBandwidthStayApart) {
  EXPECT_EQ(meanShift({{0., 0.}, {0.5, 0.}}, 0.3).size(), 2u);
  EXPECT_EQ(meanShift({{0., 0.}, {0.25, 0.}}, 0.3).size(), 1u);
  EXPECT_EQ(meanShift({}, 0.3).size(), 0u);
  EXPECT_EQ(meanShift({{1., 2.}}, 0.3).size(), 1u);
}

TEST(MeanShift, IsDeterministicAndGaussianFindsTheMean) {
  std::vector<V> pts;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (int i = 0; i < 200; ++i) pts.emplace_back(u(rng), u(rng));
  const auto a = meanShift(pts, 0.3);
  const auto b = meanShift(pts, 0.3);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].centre.x(), b[i].centre.x());
    EXPECT_EQ(a[i].centre.y(), b[i].centre.y());
  }
  const auto g =
      meanShift({{-0.1, 0.}, {0.1, 0.}, {0., 0.1}, {0., -0.1}}, 0.3, MeanShiftKernel::Gaussian);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(g[0].centre.norm(), 0., 1e-3);  // stops moving at 1e-3 * bandwidth
}

TEST(MeanShift, RefusesBadInput) {
  EXPECT_THROW(meanShift({{0., 0.}}, 0.), std::invalid_argument);
  EXPECT_THROW(meanShift({{0., std::nan("")}, {0., 0.}}, 0.3), std::invalid_argument);
}

TEST(MapQueries, InformationGainIsUnknownAreaInSquareMetres) {
  auto m = makeMap(80, 80, 0.05, Cell::Unknown);
  // a disc of radius 1 m: pi m^2 (cell counting within 1 %)
  EXPECT_NEAR(informationGain(*m, {2., 2.}, 1.0), M_PI, 0.01 * M_PI);
  const int n = countCells(*m, {2., 2.}, 1.0, Cell::Unknown);
  EXPECT_DOUBLE_EQ(informationGain(*m, {2., 2.}, 1.0), n * 0.05 * 0.05);
  fillRect(*m, 0., 0., 2., 4., Cell::Free);  // left half of the disc known
  EXPECT_NEAR(informationGain(*m, {2., 2.}, 1.0), M_PI / 2., 0.02 * M_PI);
  // outside the map counts as unknown
  auto tiny = makeMap(1, 1, 0.05, Cell::Free);
  EXPECT_NEAR(informationGain(*tiny, {0.025, 0.025}, 1.0), M_PI - 0.0025, 0.01 * M_PI);
}

TEST(MapQueries, SharedUnknownAreaIsTheLens) {
  auto m = makeMap(100, 100, 0.05, Cell::Unknown);
  // two discs of radius 1 at distance 1: lens area 2 acos(1/2) - (1/2) sqrt(3) = 1.2284 m^2
  const double lens = 2. * std::acos(0.5) - 0.5 * std::sqrt(3.);
  EXPECT_NEAR(sharedUnknownArea(*m, {2., 2.5}, {3., 2.5}, 1.0), lens, 0.03 * lens);
  EXPECT_DOUBLE_EQ(sharedUnknownArea(*m, {1., 1.}, {4., 1.}, 1.0), 0.);
}

/// 10 x 10 m at 0.1 m: free for x < 5, unknown for x >= 5, with a short wall and an unknown pocket.
std::shared_ptr<map2d::Map2D> filterWorld() {
  auto m = makeMap(100, 100, 0.1, Cell::Unknown);
  fillRect(*m, 0., 0., 5., 10., Cell::Free);
  fillRect(*m, 4., 1.0, 6., 1.1, Cell::Occupied);   // a wall across the border at y = 1.05
  fillRect(*m, 2.0, 2.0, 2.1, 2.1, Cell::Unknown);  // one unknown cell in the free half
  return m;
}

TEST(FrontierFilter, KeepsATrueFrontierAndDropsTheRest) {
  auto m = filterWorld();
  ExplorationParams params;
  FrontierFilter filter(params);
  const std::vector<V> pts{
      {4.98, 5.0},  {5.02, 5.1},  {5.0, 4.9},  // on the free/unknown border: a frontier
      {2.5, 6.0},   {2.55, 6.0},               // deep in free space: explored
      {8.0, 5.0},   {8.05, 5.0},               // deep in unknown space: isolated
      {5.0, 1.2},   {5.05, 1.25},              // next to the wall: obstacle zone
      {5.0, 8.0},   {5.02, 8.0},               // next to an invalid point
      {2.05, 2.05},                            // the unknown pocket: low information gain
  };
  const auto out = filter.update(pts, *m, 1.0, {{5.1, 8.0}});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].position.x(), 5.0, 1e-9);
  EXPECT_NEAR(out[0].position.y(), 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(out[0].info_gain, informationGain(*m, out[0].position, params.info_radius));
  EXPECT_NEAR(out[0].info_gain, M_PI / 2., 0.15);
  EXPECT_EQ(filter.dropped(DropReason::Explored), 1u);
  EXPECT_EQ(filter.dropped(DropReason::Isolated), 1u);
  EXPECT_EQ(filter.dropped(DropReason::Obstacle), 1u);
  EXPECT_EQ(filter.dropped(DropReason::Invalid), 1u);
  EXPECT_EQ(filter.dropped(DropReason::LowGain), 1u);
  EXPECT_DOUBLE_EQ(filter.lastUpdate(), 1.0);
}

TEST(FrontierFilter, KeepsStateAndForgetsExploredCentres) {
  auto m = filterWorld();
  FrontierFilter filter{ExplorationParams{}};
  filter.update({{4.98, 5.0}, {5.02, 5.1}}, *m, 0.0);
  ASSERT_EQ(filter.centres().size(), 1u);
  // no new points: the accumulated centre is still reported
  const auto again = filter.update({}, *m, 0.5);
  ASSERT_EQ(again.size(), 1u);
  // a new point nearby merges with it
  const auto merged = filter.update({{5.1, 5.05}}, *m, 1.0);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_GT(merged[0].position.x(), 5.0);
  // the area gets explored: the centre is dropped and forgotten
  fillRect(*m, 4., 4., 7., 7., Cell::Free);
  EXPECT_TRUE(filter.update({}, *m, 2.0).empty());
  EXPECT_TRUE(filter.centres().empty());
  // non-finite points are ignored
  EXPECT_TRUE(filter.update({{std::nan(""), 1.}}, *m, 3.0).empty());
  EXPECT_EQ(filter.rejectedPoints(), 1u);
}

}  // namespace
}  // namespace tmrrt::assigner
