#include "msk/emg/grip_model.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "msk/emg/normalisation.hpp"

namespace {

// Synthetic isometric trials: 10 participants × 33/66/100 % from a known two-element model
// with Gaussian force noise. Each trial's RMS windows cover the ramp up from rest (20 windows)
// and the hold at the level (40 windows); participant 7's sensor is wired backwards.
std::vector<msk::GripSample> Trials(const msk::GripModel& truth, double noise, unsigned seed, int outlier = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<msk::GripSample> s;
  for (int p = 1; p <= 10; ++p)
    for (double level : {1.0 / 3, 2.0 / 3, 1.0})
      for (int k = 0; k < 60; ++k) {
        const double hold = truth.Activation(level);
        const double e = k < 20 ? hold * (k + 0.5) / 20 : std::clamp(hold + 0.05 * n(rng), 0.0, 1.0);
        double f = truth.Force(e) + noise * n(rng);
        if (p == outlier) f = 1.0 - f;
        s.push_back({p, e, f});
      }
  return s;
}

}  // namespace

TEST_CASE("grip model: fit recovers the two-element parameters within 2 % and flags the planted outlier") {
  msk::GripModel truth;
  truth.knee_activation = 0.45;
  truth.slope_low = 0.3 / 0.45;   // F(0) = 0
  truth.slope_high = 0.7 / 0.55;  // F(1) = 1
  const std::vector<msk::GripSample> data = Trials(truth, 0.03, 42);
  const msk::GripFit fit = msk::FitGripModel(data);
  INFO("knee " << fit.model.knee_activation << " slopes " << fit.model.slope_low << ", " << fit.model.slope_high << "; RMSE mean "
               << fit.mean_rmse << " sd " << fit.sd_rmse);
  REQUIRE(fit.outliers.size() == 1);
  CHECK(fit.outliers[0] == 7);
  CHECK(fit.model.knee_activation == Approx(truth.knee_activation).epsilon(0.02));
  CHECK(fit.model.slope_low == Approx(truth.slope_low).epsilon(0.02));
  CHECK(fit.model.slope_high == Approx(truth.slope_high).epsilon(0.02));
  CHECK(fit.model.knee_force == 0.3);
  // The RMSE of the kept participants is the noise level.
  CHECK(fit.rmse == Approx(0.03).epsilon(0.1));
  // Validation on fresh "exercise" data from the same participants.
  const auto val = msk::GripErrors(fit.model, Trials(truth, 0.03, 7, /*outlier=*/-1));
  for (const auto& e : val) CHECK(e.rmse < 0.04);
}

TEST_CASE("grip model: noise-free data give the parameters to round-off, and the inverse map undoes the model") {
  msk::GripModel truth;
  truth.knee_activation = 0.38;
  truth.slope_low = 0.75;
  truth.slope_high = 1.15;
  const msk::GripFit fit = msk::FitGripModel(Trials(truth, 0.0, 3, -1));
  CHECK(fit.outliers.empty());
  CHECK(fit.model.knee_activation == Approx(0.38).margin(1e-9));
  CHECK(fit.model.slope_low == Approx(0.75).margin(1e-9));
  CHECK(fit.model.slope_high == Approx(1.15).margin(1e-9));
  for (double e = 0.05; e < 0.95; e += 0.01) CHECK(truth.Activation(truth.Force(e)) == Approx(e).margin(1e-14));
  CHECK(truth.Activation(5.0) == 1.0);  // clamped
  CHECK_THROWS_WITH(msk::FitGripModel({{1, 0.2, 0.1}, {1, 0.2, 0.2}}), Catch::Contains("at least 4"));
}

TEST_CASE("normalisation: rest minimum inside 0.5-3.0 s, maximum over every trial") {
  msk::RmsTrace a, b;
  const int n = 100;
  a.start = Eigen::VectorXd::LinSpaced(n, 0, 0.05 * (n - 1));
  a.end = a.start.array() + 0.25;
  a.rms = Eigen::VectorXd::Constant(n, 0.5);
  a.rms[2] = 0.01;   // window [0.10, 0.35): before the rest interval, ignored for the minimum
  a.rms[20] = 0.04;  // [1.00, 1.25): inside
  a.rms[59] = 0.03;  // [2.95, 3.20): overlaps the end, ignored
  b = a;
  b.rms[30] = 0.035;  // [1.50, 1.75) of the second trial: the minimum
  b.rms[80] = 2.5;    // the maximum
  const msk::IntensityRange r = msk::IntensityRangeOf({a, b});
  CHECK(r.min == 0.035);
  CHECK(r.max == 2.5);
  CHECK(r.Normalise(2.5) == 1);
  CHECK(r.Normalise(0.035) == 0);
  CHECK_THROWS_WITH(msk::IntensityRangeOf({a}, 10, 11), Catch::Contains("no RMS window lies inside"));
}
