// The FDP/EDC activation of a trial from its sEMG or grip force and a calibration's ranges
// (thesis §5.3.6): analytic signals whose RMS is known.

#include "msk/emg/grip_activation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

TEST_CASE("grip activation: a sinusoid's RMS envelope, range-normalised, gives its amplitude back, and the force route inverts the grip model") {
  const double fs = 1000;
  const int n = 6000;
  Eigen::VectorXd x(n), amplitude(n);
  for (int k = 0; k < n; ++k) {
    const double t = k / fs;
    amplitude[k] = t < 3 ? 0.2 : 0.6;  // a step in the drive at 3 s
    x[k] = 0.01 + amplitude[k] * std::sqrt(2.0) * std::sin(2 * M_PI * 100 * t);  // RMS = amplitude, a DC offset
  }
  const msk::IntensityRange range{0, 1};  // RMS 0 → 0, RMS 1 → 1
  msk::GripCalibrationOptions o;
  const Eigen::VectorXd a = msk::GripActivationFromEmg(x, fs, range, o, /*cutoff_hz=*/0);
  // Away from the step and the ends (a 0.25 s window, whole periods of 100 Hz): the amplitude.
  double worst = 0;
  for (int k = 500; k < n - 500; ++k)
    if (std::abs(k - 3000) > 130) worst = std::max(worst, std::abs(a[k] - amplitude[k]));
  INFO("worst " << worst);
  CHECK(worst < 2e-3);  // the 0.01 V offset goes with the trial's mean
  // The 1 Hz low-pass keeps the levels and smooths the step over ~0.5 s.
  const Eigen::VectorXd s = msk::GripActivationFromEmg(x, fs, range, o);
  CHECK(s[1500] == Approx(0.2).margin(5e-3));
  CHECK(s[4500] == Approx(0.6).margin(5e-3));
  CHECK(s[3000] > 0.25);
  CHECK(s[3000] < 0.55);
  // Clamped to [0, 1].
  const Eigen::VectorXd loud = msk::GripActivationFromEmg(3 * x, fs, range, o, 0);
  CHECK(loud.maxCoeff() == 1.0);
  // Force route: the grip model's inverse at the range-normalised force.
  const msk::GripModel m{0.3, 0.4, 0.75, 7.0 / 6.0};
  const Eigen::VectorXd force = (Eigen::VectorXd(3) << 100, 220, 400).finished();
  const Eigen::VectorXd af = msk::GripActivationFromForce(force, {100, 500}, m);
  CHECK(af[0] == Approx(m.Activation(0.0)));
  CHECK(af[1] == Approx(m.Activation(0.3)));
  CHECK(af[1] == Approx(0.4));  // the knee
  CHECK(af[2] == Approx(m.Activation(0.75)));
  CHECK(m.Force(af[2]) == Approx(0.75));
}
