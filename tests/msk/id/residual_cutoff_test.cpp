#include "msk/id/residual_cutoff.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

TEST_CASE("residual analysis: finds the noise level and a cutoff between the signal and the noise") {
  // A 1 Hz sine of amplitude 1 plus white noise of σ = 0.01, at 125 Hz for 4 s.
  const double dt = 1.0 / 125, sigma = 0.01;
  const int n = 500;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, sigma);
  Eigen::VectorXd clean(n), x(n);
  for (int k = 0; k < n; ++k) {
    clean[k] = std::sin(2 * M_PI * 1.0 * k * dt);
    x[k] = clean[k] + noise(rng);
  }
  const msk::ResidualCutoff r = msk::ChooseCutoffByResidual(x, dt);
  INFO("cutoff " << r.cutoff_hz << " Hz, noise estimate " << r.noise_rms);
  // The intercept of the noise line is the noise's RMS (Winter §3.4.4.3), here within 15 %.
  CHECK(r.noise_rms == Approx(sigma).epsilon(0.15));
  // Above the signal (1 Hz) and well below the noise band (15.6 Hz).
  CHECK(r.cutoff_hz > 1.0);
  CHECK(r.cutoff_hz < 8.0);
  // Ten times the noise: the cutoff comes down.
  for (int k = 0; k < n; ++k) x[k] = clean[k] + 10 * noise(rng);
  const msk::ResidualCutoff noisier = msk::ChooseCutoffByResidual(x, dt);
  CHECK(noisier.noise_rms == Approx(10 * sigma).epsilon(0.15));
  CHECK(noisier.cutoff_hz < r.cutoff_hz);
  CHECK_THROWS(msk::ChooseCutoffByResidual(x, 0));
}
