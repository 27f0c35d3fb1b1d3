#include "phri/mp/block_task.hpp"

#include <algorithm>
#include <cmath>

#include "phri/align/cubic_spline.hpp"

namespace phri {

std::vector<BlockConfiguration> BlockConfigurations() {
  std::vector<BlockConfiguration> c(4);
  // Four zones the person heads for in four directions from the start (+84°, +34°, −34°,
  // −65°), so that the first half second tells them apart; the blocks make the paths bend
  // (A, B, C) and their lengths differ (C the longest, D the shortest).
  // A: round the left of a block standing on the straight line to a zone 30 cm ahead.
  c[0].name = "A: left of the block";
  c[0].via = {{0.15, 0.10}};
  c[0].zone = {0.30, 0.0};
  c[0].blocks = {{{0.15, -0.01}, {0.03, 0.06}}};
  // B: the same zone, round the right of a block set the other way.
  c[1].name = "B: right of the block";
  c[1].via = {{0.15, -0.10}};
  c[1].zone = {0.30, 0.0};
  c[1].blocks = {{{0.15, 0.01}, {0.03, 0.06}}};
  // C: over a wall: up past its end, then across to a zone beyond it (the longest).
  c[2].name = "C: over the wall";
  c[2].via = {{0.02, 0.20}};
  c[2].zone = {0.22, 0.26};
  c[2].blocks = {{{0.15, 0.15}, {0.08, 0.02}}};
  // D: a short straight reach between two blocks (the shortest).
  c[3].name = "D: between the blocks";
  c[3].via = {{0.05, -0.11}};
  c[3].zone = {0.10, -0.22};
  c[3].blocks = {{{0.12, -0.09}, {0.03, 0.03}}, {{-0.02, -0.15}, {0.02, 0.03}}};
  return c;
}

IntentTrial GenerateBlockTrial(const std::vector<BlockConfiguration>& configurations, int label, const HandlePhysics& ph, std::mt19937_64& rng,
                               std::normal_distribution<double>& N01, double pace_spread) {
  const BlockConfiguration& c = configurations.at(static_cast<size_t>(label));
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Eigen::Vector2d> points{Eigen::Vector2d(0.003 * N01(rng), 0.003 * N01(rng))};
  for (const Eigen::Vector2d& v : c.via) points.push_back(v + 0.01 * Eigen::Vector2d(N01(rng), N01(rng)));
  points.push_back(c.zone + 0.005 * Eigen::Vector2d(N01(rng), N01(rng)));
  // Chord-length knots u ∈ [0, 1] and the spline through the points.
  Eigen::VectorXd u(static_cast<Eigen::Index>(points.size()));
  Eigen::MatrixXd y(static_cast<Eigen::Index>(points.size()), 2);
  double length = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    if (k) length += (points[k] - points[k - 1]).norm();
    u[static_cast<Eigen::Index>(k)] = length;
    y.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
  }
  u /= length;
  const NaturalCubicSpline path(u, y);
  const double duration = (0.8 + length / 0.3) * (1 - pace_spread + 2 * pace_spread * U(rng));
  // p(t) = P(u(t)), u minimum jerk in t/T; velocity and acceleration by the chain rule.
  auto motion = [&](double time) {
    const double tau = std::clamp(time / duration, 0.0, 1.0), T = duration;
    const double uv = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    const double du = 30 * tau * tau * (1 - tau) * (1 - tau) / T, ddu = 60 * tau * (1 - tau) * (1 - 2 * tau) / (T * T);
    Eigen::RowVectorXd p(2), dp(2), d2p(2);
    path.Evaluate(uv, 0, p);
    path.Evaluate(uv, 1, dp);
    path.Evaluate(uv, 2, d2p);
    return HandleMotion{p.transpose(), du * dp.transpose(), (ddu * dp + du * du * d2p).transpose()};
  };
  IntentTrial t = RecordHandleMotion(motion, duration, ph, rng, N01);
  t.label = label;
  return t;
}

bool TouchesBlock(const BlockConfiguration& c, const Eigen::Ref<const Eigen::MatrixXd>& path) {
  for (Eigen::Index k = 0; k < path.rows(); ++k)
    for (const Block& b : c.blocks)
      if (b.Contains(path.row(k).head<2>().transpose())) return true;
  return false;
}

}  // namespace phri
