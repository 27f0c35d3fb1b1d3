#include "phri/mp/intent_trials.hpp"

#include <cmath>

namespace phri {

std::vector<IntentTrial> GenerateIntentTrials(IntentTask task, int label, int count, const HandlePhysics& ph, std::mt19937_64& rng) {
  std::normal_distribution<double> N01(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<IntentTrial> out;
  for (int c = 0; c < count; ++c) {
    IntentTrial t;
    t.label = label;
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
    const int n = static_cast<int>(std::lround(duration * ph.rate)) + 1;
    const Eigen::Vector2d along = end - start, side = Eigen::Vector2d(-along.y(), along.x()).normalized();
    t.truth.resize(n, 2);
    for (int k = 0; k < n; ++k) {
      const double tau = static_cast<double>(k) / (n - 1);
      const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
      t.truth.row(k) = (start + s * along + bow * std::sin(M_PI * s) * side).transpose();
    }
    // Velocity and acceleration of the true path by central differences (one-sided at the ends).
    const double dt = 1.0 / ph.rate;
    Eigen::MatrixXd v(n, 2), a(n, 2);
    for (int k = 0; k < n; ++k) {
      const int lo = std::max(k - 1, 0), hi = std::min(k + 1, n - 1);
      v.row(k) = (t.truth.row(hi) - t.truth.row(lo)) / ((hi - lo) * dt);
    }
    for (int k = 0; k < n; ++k) {
      const int lo = std::max(k - 1, 0), hi = std::min(k + 1, n - 1);
      a.row(k) = (v.row(hi) - v.row(lo)) / ((hi - lo) * dt);
    }
    const Eigen::Vector2d bias(ph.bias * N01(rng), ph.bias * N01(rng));
    t.forces.resize(n, 2);
    t.positions.resize(n, 2);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < 2; ++j) {
        t.forces(k, j) = ph.mass * a(k, j) + ph.damping * v(k, j) + bias[j] + ph.force_noise * N01(rng);
        t.positions(k, j) = t.truth(k, j) + ph.position_noise * N01(rng);
      }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace phri
