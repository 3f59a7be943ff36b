#include "tmrrt/plugins/markers.h"

#include <cmath>

#include <geometry_msgs/Point.h>

#include "tmrrt/plugins/conversions.h"

namespace tmrrt::plugins {

namespace {

visualization_msgs::Marker base(const MarkerStyle& style, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = style.frame_id;
  m.header.stamp = style.stamp;
  m.ns = style.ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.;
  m.scale.x = m.scale.y = m.scale.z = style.scale;
  m.color.r = style.r;
  m.color.g = style.g;
  m.color.b = style.b;
  m.color.a = style.a;
  return m;
}

bool finite(const Eigen::Vector2d& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

geometry_msgs::Point point(const Eigen::Vector2d& p) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  return q;
}

}  // namespace

visualization_msgs::Marker pointsMarker(const std::vector<Eigen::Vector2d>& points,
                                        const MarkerStyle& style) {
  auto m = base(style, style.id, visualization_msgs::Marker::POINTS);
  m.points.reserve(points.size());
  for (const auto& p : points)
    if (finite(p)) m.points.push_back(point(p));
  return m;
}

visualization_msgs::Marker treeMarker(const std::vector<Edge2D>& edges, const MarkerStyle& style) {
  auto m = base(style, style.id, visualization_msgs::Marker::LINE_LIST);
  m.scale.y = m.scale.z = 0.;  // LINE_LIST uses scale.x only
  m.points.reserve(2 * edges.size());
  for (const auto& [a, b] : edges) {
    if (!finite(a) || !finite(b)) continue;
    m.points.push_back(point(a));
    m.points.push_back(point(b));
  }
  return m;
}

visualization_msgs::MarkerArray goalMarkers(
    const std::vector<std::optional<assigner::Pose2D>>& goals,
    const std::vector<std::string>& names, const MarkerStyle& style) {
  visualization_msgs::MarkerArray out;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const int id = style.id + 2 * static_cast<int>(i);
    const auto& g = goals[i];
    auto arrow = base(style, id, visualization_msgs::Marker::ARROW);
    auto text = base(style, id + 1, visualization_msgs::Marker::TEXT_VIEW_FACING);
    const bool valid = g && std::isfinite(g->x) && std::isfinite(g->y) && std::isfinite(g->yaw);
    if (!valid) {
      arrow.action = text.action = visualization_msgs::Marker::DELETE;
    } else {
      arrow.pose = toMsg(*g);
      arrow.scale.x = 4. * style.scale;  // shaft length [m]
      arrow.scale.y = arrow.scale.z = style.scale;
      text.pose.position.x = g->x;
      text.pose.position.y = g->y;
      text.pose.position.z = 2. * style.scale;
      text.scale.x = text.scale.y = 0.;
      text.scale.z = 2. * style.scale;  // text height [m]
      text.text = i < names.size() ? names[i] : std::string();
    }
    out.markers.push_back(arrow);
    out.markers.push_back(text);
  }
  return out;
}

visualization_msgs::Marker deleteAllMarker(const MarkerStyle& style) {
  auto m = base(style, style.id, visualization_msgs::Marker::CUBE);
  m.action = visualization_msgs::Marker::DELETEALL;
  return m;
}

}  // namespace tmrrt::plugins
