#include "tmrrt/sim/kinematics.h"

#include <algorithm>
#include <cmath>

namespace tmrrt::sim {

Twist limitTwist(const Twist& cmd, const Twist& current, const RobotParams& limits, double dt,
                 double speed_factor) {
  const double vmax = limits.max_linear * speed_factor, wmax = limits.max_angular * speed_factor;
  Twist out;
  out.v = std::clamp(cmd.v, -vmax, vmax);
  out.w = std::clamp(cmd.w, -wmax, wmax);
  const double dv = limits.accel_linear * dt, dw = limits.accel_angular * dt;
  out.v = std::clamp(out.v, current.v - dv, current.v + dv);
  out.w = std::clamp(out.w, current.w - dw, current.w + dw);
  return out;
}

Pose2D integrateUnicycle(const Pose2D& p, const Twist& t, double dt) {
  Pose2D q = p;
  const double dth = t.w * dt;
  // Chord of the arc: length v dt sin(dth/2) / (dth/2), along the mean heading. The same as
  // r (sin(yaw + dth) - sin(yaw)) with r = v / w, without its cancellation when w is tiny.
  const double half = 0.5 * dth;
  const double sinc = std::abs(half) < 1e-9 ? 1. : std::sin(half) / half;
  const double chord = t.v * dt * sinc;
  q.x += chord * std::cos(p.yaw + half);
  q.y += chord * std::sin(p.yaw + half);
  q.yaw = wrapAngle(p.yaw + dth);
  return q;
}

double wrapAngle(double a) {
  a = std::remainder(a, 2. * M_PI);
  return a <= -M_PI ? a + 2. * M_PI : a;
}

Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

Pose2D inverse(const Pose2D& a) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {-(c * a.x + s * a.y), -(-s * a.x + c * a.y), wrapAngle(-a.yaw)};
}

}  // namespace tmrrt::sim
