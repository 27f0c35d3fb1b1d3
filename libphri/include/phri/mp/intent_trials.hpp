#pragma once
/// @file
/// Generated interaction trials for evaluating intent inference (issue 10's protocol): a person
/// moves the admittance-controlled handle along a planar path; what the robot records is the
/// handle's physics, not an invented intent signal:
///   F = m a + b v + bias + noise   (force-torque sensor, the handle's apparent mass and damping),
///   y = p + position noise         (the robot's measured endpoint; large for an elastic-joint
///                                   robot or a compliant handle).
/// The forces are read at the sensor's 125 Hz and resampled onto the robot's 100 Hz clock by
/// natural cubic spline; each trial keeps the movement only, where the robot's speed is above
/// 2.5 cm/s (thesis §4.5).
/// Paths are minimum-jerk in time, s(τ) = 10τ³ − 15τ⁴ + 6τ⁵:
/// - two targets: from a start near the origin to (0.20, ±0.10) m, with a sideways bow of
///   N(0, 1 cm) so that no two demonstrations are alike;
/// - obstacle: from near the origin to (0.30, 0) m round an obstacle of radius 3 cm at
///   (0.15, 0), above or below it by a bow of 7 ± 0.5 cm.

#include <Eigen/Core>
#include <functional>
#include <random>
#include <vector>

namespace phri {

struct HandlePhysics {
  double mass = 3;              ///< apparent mass, kg
  double damping = 10;          ///< N·s/m
  double force_noise = 0.5;     ///< N, standard deviation per sample and axis
  double bias = 0.3;            ///< N, standard deviation of each trial's constant offset per axis
  double position_noise = 5e-5; ///< m, standard deviation per sample and axis
  double rate = 100;            ///< Hz, robot clock (forces resampled onto it)
  double sensor_rate = 125;     ///< Hz, force-torque sensor clock
};

enum class IntentTask { kTwoTargets, kObstacle };

struct IntentTrial {
  int label = 0;               ///< target (two targets) or side (obstacle: 0 above, 1 below)
  Eigen::MatrixXd truth;       ///< N x 2, the true endpoint path
  Eigen::MatrixXd positions;   ///< N x 2, as measured
  Eigen::MatrixXd forces;      ///< N x 2, as measured
};

/// Obstacle geometry of the obstacle task.
struct Obstacle {
  Eigen::Vector2d centre{0.15, 0.0};
  double radius = 0.03;
};

/// The handle's grip point, velocity and acceleration at a time (m, m/s, m/s²), in the plane.
struct HandleMotion {
  Eigen::Vector2d p, v, a;
};

/// What the robot records of a planar handle motion lasting `duration` (s): the sensor's
/// forces through the handle's physics at its rate, resampled onto the robot's clock, the
/// measured positions, the truth; the movement only (robot speed above 2.5 cm/s). The noise
/// comes from `normal` (N(0, 1)) on `rng`: the caller's, whose cached draw is part of the stream.
IntentTrial RecordHandleMotion(const std::function<HandleMotion(double)>& motion, double duration, const HandlePhysics& physics, std::mt19937_64& rng,
                               std::normal_distribution<double>& normal);

/// `count` trials of one label, drawn with `rng`.
std::vector<IntentTrial> GenerateIntentTrials(IntentTask task, int label, int count, const HandlePhysics& physics, std::mt19937_64& rng);

}  // namespace phri
