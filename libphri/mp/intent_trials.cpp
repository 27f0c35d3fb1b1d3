#include "phri/mp/intent_trials.hpp"

#include <algorithm>
#include <cmath>

#include "phri/align/cubic_spline.hpp"
#include "phri/assess/movement_segmentation.hpp"

namespace phri {

IntentTrial RecordHandleMotion(const std::function<HandleMotion(double)>& motion, double duration, const HandlePhysics& ph, std::mt19937_64& rng,
                               std::normal_distribution<double>& N01) {
  IntentTrial t;
  // The sensor reads the handle's physics on its own clock; the robot resamples the readings
  // onto its clock by natural cubic spline (as CalcHandLoadTrajectory does).
  const int ns = static_cast<int>(std::floor(duration * ph.sensor_rate)) + 1;
  Eigen::VectorXd ts(ns);
  Eigen::MatrixXd reading(ns, 2);
  const Eigen::Vector2d bias(ph.bias * N01(rng), ph.bias * N01(rng));
  for (int k = 0; k < ns; ++k) {
    ts[k] = k / ph.sensor_rate;
    const HandleMotion m = motion(ts[k]);
    for (int j = 0; j < 2; ++j) reading(k, j) = ph.mass * m.a[j] + ph.damping * m.v[j] + bias[j] + ph.force_noise * N01(rng);
  }
  const NaturalCubicSpline sensor(ts, reading);
  const int n = static_cast<int>(std::floor(ts[ns - 1] * ph.rate)) + 1;  // robot samples inside the sensor's span
  Eigen::VectorXd tr(n), speed(n);
  Eigen::MatrixXd truth(n, 2);
  for (int k = 0; k < n; ++k) {
    tr[k] = k / ph.rate;
    const HandleMotion m = motion(tr[k]);
    truth.row(k) = m.p.transpose();
    speed[k] = m.v.norm();
  }
  const Eigen::MatrixXd forces = sensor.Sample(tr);
  // The movement: where the robot's own speed (the velocity its admittance controller
  // commands, free of the position noise) is above 2.5 cm/s.
  const MovementSegment seg = SegmentMovement(speed);
  const int first = seg.found ? seg.start : 0, count_kept = seg.found ? seg.end - seg.start + 1 : n;
  t.truth = truth.middleRows(first, count_kept);
  t.forces = forces.middleRows(first, count_kept);
  t.positions.resize(count_kept, 2);
  for (int k = 0; k < count_kept; ++k)
    for (int j = 0; j < 2; ++j) t.positions(k, j) = t.truth(k, j) + ph.position_noise * N01(rng);
  return t;
}

std::vector<IntentTrial> GenerateIntentTrials(IntentTask task, int label, int count, const HandlePhysics& ph, std::mt19937_64& rng) {
  std::normal_distribution<double> N01(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<IntentTrial> out;
  for (int c = 0; c < count; ++c) {
    const Eigen::Vector2d start(0.005 * N01(rng), 0.005 * N01(rng));
    Eigen::Vector2d end;
    double bow;  // sideways displacement at mid-path, m
    if (task == IntentTask::kTwoTargets) {
      end = Eigen::Vector2d(0.20, label == 0 ? 0.10 : -0.10) + 0.005 * Eigen::Vector2d(N01(rng), N01(rng));
      bow = 0.01 * N01(rng);
    } else {
      end = Eigen::Vector2d(0.30, 0.0) + 0.005 * Eigen::Vector2d(N01(rng), N01(rng));
      bow = (label == 0 ? 1 : -1) * (0.07 + 0.005 * N01(rng));
    }
    const double duration = 1.2 + 0.4 * U(rng);  // s
    const Eigen::Vector2d along = end - start, side = Eigen::Vector2d(-along.y(), along.x()).normalized();
    // The path p(t) = start + s·along + bow·sin(πs)·side with s(τ) minimum jerk, τ = t/T, and
    // its exact velocity and acceleration (chain rule through s).
    auto motion = [&](double time) {
      const double tau = std::clamp(time / duration, 0.0, 1.0), T = duration;
      const double sv = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
      const double ds = 30 * tau * tau * (1 - tau) * (1 - tau) / T, dds = 60 * tau * (1 - tau) * (1 - 2 * tau) / (T * T);
      const Eigen::Vector2d dp_ds = along + bow * M_PI * std::cos(M_PI * sv) * side, d2p_ds2 = -bow * M_PI * M_PI * std::sin(M_PI * sv) * side;
      return HandleMotion{start + sv * along + bow * std::sin(M_PI * sv) * side, ds * dp_ds, dds * dp_ds + ds * ds * d2p_ds2};
    };
    IntentTrial t = RecordHandleMotion(motion, duration, ph, rng, N01);
    t.label = label;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace phri
