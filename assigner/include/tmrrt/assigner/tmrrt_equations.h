// The equations of TM-RRT (Lau et al., RA-L 2022, Sec. III-B), as pure functions.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "tmrrt/assigner/params.h"

namespace tmrrt::assigner {

/// Eq. 2, hysteresis gain: h_gain if |x_r - x_fp| <= h_rad, else 1. The printed case "h_gain >
/// 1.0" is the constraint on the gain; the complement of the first case (distance <= h_rad) is
/// its condition.
double hysteresisGain(double distance, double h_rad, double h_gain);

/// Eq. 3, relative-distance factor: m = min_g |x_g - x_fp| / rp_dist over the other robots' current
/// goals x_g, clamped to [0.01, 1]. The printed middle condition ("0.01 >= max(...)/rp_dist <= 1")
/// is garbled; the text says min and clamp, which is what the outer cases give. With no other
/// robot, f = 1 (nothing to keep away from).
double relativeDistanceFactor(const Eigen::Vector2d& frontier,
                              const std::vector<Eigen::Vector2d>& other_goals, double rp_dist);

/// Eq. 4, adaptive duration k [s] for a goal at distance d [m]: t_pm if d < lower; t_pm * d if
/// lower <= d <= z; t_pm * z if d > z. The paper prints lower = h_rad (TmrrtParams::
/// durationMinDistance()); the public code hard-codes lower = 1 m, z = 10 m.
double adaptiveDuration(double distance, double t_pm, double lower, double z);
/// Eq. 4 with the parameters of `p`.
double adaptiveDuration(double distance, const TmrrtParams& p);

/// Eq. 1, revenue R = lambda * h * I * f - C.
double revenue(double lambda, double h, double info_gain, double f, double cost);

/// Algorithm 2's interruption rule for a busy robot at distance d [m] from its current goal: it may
/// be re-assigned unless near_factor * h_rad < d <= far_factor * rp_dist (the algorithm's skip
/// condition; the text: "interruption only when the AGV is either very close to the goal or too far
/// away from the goal").
bool interruptible(double distance_to_goal, const TmrrtParams& p);
/// The public assigner.py's rule (TmrrtParams::interruption = Code): a busy robot keeps its goal
/// when h_rad <= d <= 1.5 rp_dist, or when d <= h_rad and more than non_interrupt_time [s] has
/// elapsed since the goal was sent.
bool interruptibleAsCode(double distance_to_goal, double elapsed, const TmrrtParams& p);

}  // namespace tmrrt::assigner
