// The grip calibration session end to end on simulated participants with known truth (thesis
// §5.3–5.5.1): the generator (libtrial) against the analysis (libmsk/emg).

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "msk/emg/grip_calibration.hpp"
#include "msk/emg/grip_cohort.hpp"
#include "msk/io/grip_session_file.hpp"
#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "trial/grip_session_simulation.hpp"

namespace {

// The truth expressed in the session's normalised units: a drive a gives the RMS
// √((g a)² + n²) (gain g, electrode noise n), which the session's measured range maps to
// [0, 1]; the force is already a fraction of MVC and the 100 % trials reach it.
double MappedActivation(const trial::GripParticipant& p, const msk::GripCalibration& c, double a) {
  return c.fdp.Normalise(std::hypot(p.gain[0] * a, p.noise[0]));
}

// RMS over drives 0.1…1 of the fitted force at the mapped activation against the true force.
double CurveError(const trial::GripParticipant& p, const msk::GripCalibration& c) {
  double ss = 0;
  int n = 0;
  for (double a = 0.1; a <= 1.0 + 1e-9; a += 0.01, ++n) ss += std::pow(c.fit.model.Force(MappedActivation(p, c, a)) - p.grip.Force(a), 2);
  return std::sqrt(ss / n);
}

}  // namespace

TEST_CASE("grip session: on 10 simulated participants the fit recovers each one's grip relation and flags exactly the planted outlier trials") {
  double worst_knee = 0, worst_curve = 0, worst_raw_knee = 0, worst_slope = 0, mean_validation = 0, loudest_knee_ratio = 0;
  int planted = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    trial::GripSessionSpec spec;
    spec.participant = "P" + std::to_string(seed);
    spec.seed = seed;
    spec.outliers = seed % 3 == 0 ? 2 : seed % 2;  // 0, 1 or 2 slipped FDP electrodes
    const trial::SimulatedGripSession sim = trial::SimulateGripSession(spec);
    const msk::GripCalibration c = msk::CalibrateGrip(sim.session);
    const trial::GripParticipant& p = sim.truth;
    INFO(spec.participant << ": true knee " << p.grip.knee_activation << " (normalised " << MappedActivation(p, c, p.grip.knee_activation)
                          << "), fitted " << c.fit.model.knee_activation << "; slopes " << p.grip.slope_low << "/" << p.grip.slope_high
                          << " fitted " << c.fit.model.slope_low << "/" << c.fit.model.slope_high);
    CHECK(c.fit.outliers == sim.outlier_trials);
    planted += static_cast<int>(sim.outlier_trials.size());
    for (size_t k = 0; k < c.trials.size(); ++k) CHECK(c.trials[k].used);  // nothing else is wrong with these sessions
    const double knee = std::abs(c.fit.model.knee_activation - MappedActivation(p, c, p.grip.knee_activation));
    worst_knee = std::max(worst_knee, knee);
    worst_raw_knee = std::max(worst_raw_knee, std::abs(c.fit.model.knee_activation - p.grip.knee_activation));
    // The thesis' top of the range, the loudest window, is an extreme value: it shrinks every
    // normalised activation, the knee with them.
    msk::GripCalibrationOptions loudest;
    loudest.range_top = msk::RangeTop::kLoudestWindow;
    loudest_knee_ratio += msk::CalibrateGrip(sim.session, loudest).fit.model.knee_activation / p.grip.knee_activation / 10;
    worst_curve = std::max(worst_curve, CurveError(p, c));
    // The slopes in normalised units: force per unit of normalised activation, E = (g a − min)/(max − min)
    // so dF/dE = s (max − min)/g.
    const double per_unit = (c.fdp.max - c.fdp.min) / p.gain[0];
    worst_slope = std::max({worst_slope, std::abs(c.fit.model.slope_low / (p.grip.slope_low * per_unit) - 1),
                            std::abs(c.fit.model.slope_high / (p.grip.slope_high * per_unit) - 1)});
    mean_validation += c.validation_rmse / 10;
    // The top of the force range is the participant's MVC: the 100 % trials reach it, less the
    // ±3 % wobble of the hold that the drive's ceiling clips.
    CHECK(c.force.max == Approx(p.mvc).epsilon(0.03));
  }
  INFO("worst knee error " << worst_knee << " (against the raw drive: " << worst_raw_knee << "), worst slope error " << worst_slope << ", worst curve error " << worst_curve
                           << ", mean exercise RMSE " << mean_validation << " (thesis 0.2035), loudest-window knee ratio " << loudest_knee_ratio);
  CHECK(planted == 9);
  // Bounds: the 0.25 s RMS windows of 4-pole 40–150 Hz noise scatter by ~10 %, which the
  // fit averages over ~1300 window pairs; what is left is the piecewise-linear fit of a
  // relation the RMS makes slightly curved (√((g a)² + n²)) and the top of the range (the
  // strongest hold's median). Mapped through the measured range, the knee is within 0.03 and
  // the curve within 0.03 RMS of force; against the raw drive, the knee within 0.05.
  CHECK(worst_knee < 0.03);
  CHECK(worst_curve < 0.03);
  CHECK(worst_raw_knee < 0.05);
  // The slopes trade off against the knee (a knee 0.02 off moves both): each within 20 %
  // (0.17 measured), while the curve they make stays within 0.03 of force.
  CHECK(worst_slope < 0.2);
  INFO("loudest-window range: fitted knee / true knee " << loudest_knee_ratio);
  CHECK(loudest_knee_ratio < 0.9);
  CHECK(mean_validation > 0.01);
  CHECK(mean_validation < 0.1);
}

TEST_CASE("grip session: the fatigue ANOVA (first against last two 100 % trials, ten participants) finds a 10 % spectral drop and no drop where there is none") {
  int false_alarms = 0, detections = 0;
  for (unsigned cohort = 0; cohort < 10; ++cohort) {
    for (const double drop : {0.0, 0.1}) {
      std::vector<msk::GripCalibration> members;
      for (unsigned p = 1; p <= 10; ++p) {
        trial::GripSessionSpec spec;
        spec.seed = 1000 * cohort + p;
        spec.fatigue = drop;
        members.push_back(msk::CalibrateGrip(trial::SimulateGripSession(spec).session));
      }
      const msk::GripCohort c = msk::PoolGripCalibrations(members);
      REQUIRE(c.fatigue.welch[0].df_within == 38);  // F(1, 38) as in the thesis
      INFO("cohort " << cohort << " drop " << drop << ": Welch F = " << c.fatigue.welch[0].F << ", p = " << c.fatigue.welch[0].p);
      if (drop == 0) false_alarms += c.fatigue.welch[0].p < 0.05;
      else detections += c.fatigue.welch[0].p < 0.05;
    }
  }
  INFO("false alarms " << false_alarms << "/10, detections " << detections << "/10");
  CHECK(false_alarms <= 1);
  CHECK(detections >= 9);
}

TEST_CASE("grip session: a missing file, a flat-line channel and a grip that never reached its level are reported per trial and the rest is calibrated") {
  const std::string dir = test::ScratchDir("grip_session_faults");
  trial::GripSessionSpec spec;
  spec.seed = 7;
  const trial::SimulatedGripSession sim = trial::SimulateGripSession(spec);
  trial::WriteGripSession(sim, dir);
  const auto& t = sim.session.trials;
  std::filesystem::remove(dir + "/" + t[1].emg_file);  // missing
  msk::Table flat = t[4].emg;                            // FDP electrode off: the amplifier's offset only
  flat.values.col(0).setConstant(2e-4);
  msk::WriteStorage(dir + "/" + t[4].emg_file, flat);
  msk::Table weak = t[8].grip;  // a 100 % trial squeezed at a fifth
  weak.values *= 0.2;
  msk::WriteStorage(dir + "/" + t[8].grip_file, weak);
  const msk::GripSession s = msk::ReadGripSession(dir + "/session.json");
  REQUIRE(s.trials.size() == 18);
  const msk::GripCalibration c = msk::CalibrateGrip(s);
  CHECK_FALSE(c.trials[1].used);
  CHECK_THAT(c.trials[1].problem, Catch::Contains(t[1].emg_file) && Catch::Contains("no such file"));
  CHECK_FALSE(c.trials[4].used);
  CHECK_THAT(c.trials[4].problem, Catch::Contains("FDP is a flat line"));
  CHECK_FALSE(c.trials[8].used);
  CHECK_THAT(c.trials[8].problem, Catch::Contains("the grip peaked at") && Catch::Contains("instructed 100 %"));
  int used = 0;
  for (const auto& r : c.trials) used += r.used;
  CHECK(used == 15);
  // The other trials still give the participant's model.
  CHECK(std::abs(c.fit.model.knee_activation - c.fdp.Normalise(std::hypot(sim.truth.gain[0] * sim.truth.grip.knee_activation, sim.truth.noise[0]))) < 0.03);
  const std::string report = msk::GripCalibrationReport(s, c);
  CHECK_THAT(report, Catch::Contains("no such file") && Catch::Contains("flat line") && Catch::Contains("the grip peaked at"));
}

TEST_CASE("grip session: a malformed manifest names the file and the key") {
  const std::string dir = test::ScratchDir("grip_session_bad_manifest");
  std::ofstream(dir + "/session.json") << R"({"trials": [{"name": "a", "kind": "isometric", "level": 1.5, "cue_s": 3, "hold_s": 5, "emg": "a.sto", "grip": "b.sto"}]})";
  CHECK_THROWS_WITH(msk::ReadGripSession(dir + "/session.json"), Catch::Contains(dir + "/session.json") && Catch::Contains("trials[0].level"));
  std::ofstream(dir + "/kind.json") << R"({"trials": [{"name": "a", "kind": "static", "level": 1, "cue_s": 3, "hold_s": 5, "emg": "a.sto", "grip": "b.sto"}]})";
  CHECK_THROWS_WITH(msk::ReadGripSession(dir + "/kind.json"), Catch::Contains("trials[0].kind") && Catch::Contains("isometric or exercise"));
}
