// Unicycle kinematics with velocity and acceleration limits.
#pragma once

#include "tmrrt/sim/config.h"

namespace tmrrt::sim {

/// \brief Body velocity: linear [m/s] along the heading, angular [rad/s].
struct Twist {
  double v{0.};
  double w{0.};
};

/// Clamp a commanded twist to the velocity limits (scaled by `speed_factor`) and to what the
/// acceleration limits allow from `current` within `dt` [s].
Twist limitTwist(const Twist& cmd, const Twist& current, const RobotParams& limits, double dt,
                 double speed_factor = 1.);

/// Exact unicycle motion for `dt` [s] at a constant twist (arc, or a line when w = 0).
Pose2D integrateUnicycle(const Pose2D& pose, const Twist& twist, double dt);

/// Wrap an angle to (-pi, pi] [rad].
double wrapAngle(double a);

/// Frame composition: `b` expressed in `a`'s frame, mapped out (a (+) b).
Pose2D compose(const Pose2D& a, const Pose2D& b);
/// The inverse transform of a pose.
Pose2D inverse(const Pose2D& a);

}  // namespace tmrrt::sim
