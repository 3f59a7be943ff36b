#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tmrrt/plugins/markers.h"

namespace tp = tmrrt::plugins;
using visualization_msgs::Marker;

TEST(Markers, PointsSkipNonFinite) {
  tp::MarkerStyle s;
  s.frame_id = "map";
  s.ns = "frontiers";
  s.id = 3;
  s.scale = 0.2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto m = tp::pointsMarker({{1., 2.}, {nan, 0.}, {3., 4.}}, s);
  EXPECT_EQ(m.type, Marker::POINTS);
  EXPECT_EQ(m.action, Marker::ADD);
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_EQ(m.ns, "frontiers");
  EXPECT_EQ(m.id, 3);
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_DOUBLE_EQ(m.points[1].x, 3.);
  EXPECT_DOUBLE_EQ(m.scale.x, 0.2);
  EXPECT_DOUBLE_EQ(m.pose.orientation.w, 1.);
}

TEST(Markers, TreeIsALineListWithTwoPointsPerEdge) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto m = tp::treeMarker({{{0., 0.}, {1., 0.}}, {{1., 0.}, {1., 1.}}, {{0., 0.}, {inf, 1.}}},
                                tp::MarkerStyle{});
  EXPECT_EQ(m.type, Marker::LINE_LIST);
  ASSERT_EQ(m.points.size(), 4u);
  EXPECT_DOUBLE_EQ(m.points[3].y, 1.);
}

TEST(Markers, GoalsAddOrDeletePerRobot) {
  tp::MarkerStyle s;
  s.id = 10;
  const auto a = tp::goalMarkers({tmrrt::assigner::Pose2D{1., 2., 0.5}, std::nullopt},
                                 {"robot_1", "robot_2"}, s);
  ASSERT_EQ(a.markers.size(), 4u);
  EXPECT_EQ(a.markers[0].type, Marker::ARROW);
  EXPECT_EQ(a.markers[0].id, 10);
  EXPECT_EQ(a.markers[0].action, Marker::ADD);
  EXPECT_DOUBLE_EQ(a.markers[0].pose.position.x, 1.);
  EXPECT_NEAR(2. * std::atan2(a.markers[0].pose.orientation.z, a.markers[0].pose.orientation.w),
              0.5, 1e-12);
  EXPECT_EQ(a.markers[1].type, Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(a.markers[1].text, "robot_1");
  EXPECT_EQ(a.markers[2].id, 12);
  EXPECT_EQ(a.markers[2].action, Marker::DELETE);
  EXPECT_EQ(a.markers[3].action, Marker::DELETE);
  EXPECT_EQ(tp::deleteAllMarker(s).action, Marker::DELETEALL);
}
