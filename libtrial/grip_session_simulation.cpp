#include "trial/grip_session_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "msk/core/error.hpp"
#include "msk/emg/butterworth.hpp"
#include "msk/emg/linear_filter.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/grip_session_file.hpp"
#include "msk/io/storage_file.hpp"

namespace trial {
namespace {

// Hz: the sEMG carrier's band before fatigue, a 4-pole band-pass peaking near 77 Hz (surface
// EMG's power lies mostly in 20–250 Hz with its peak at 50–100 Hz).
constexpr double kBandLow = 40, kBandHigh = 150;

// Smooth step 0 → 1 over [0, 1] (raised cosine).
double Ramp(double x) { return x <= 0 ? 0 : x >= 1 ? 1 : 0.5 - 0.5 * std::cos(M_PI * x); }

}  // namespace

GripParticipant DrawGripParticipant(std::mt19937_64& rng, const std::string& id) {
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  GripParticipant p;
  p.id = id;
  const double knee = std::clamp(0.42 + 0.06 * N(rng), 0.28, 0.6);
  p.grip.knee_force = 0.3;
  p.grip.knee_activation = knee;
  p.grip.slope_low = 0.3 / knee * (1 + 0.08 * N(rng));
  p.grip.slope_high = 0.7 / (1 - knee);
  p.mvc = std::max(150.0, 400 + 60 * N(rng));
  p.gain[0] = 1e-3 * (0.6 + 0.8 * U(rng));
  p.gain[1] = 1e-3 * (0.4 + 0.6 * U(rng));
  p.edc_ratio = 0.8 + 0.2 * U(rng);
  p.baseline[0] = 1e-4 * (4 * U(rng) - 2);
  p.baseline[1] = 1e-4 * (4 * U(rng) - 2);
  p.noise[0] = p.noise[1] = 1e-5;
  p.spectrum_scale = std::clamp(1 + 0.05 * N(rng), 0.85, 1.15);
  return p;
}

Eigen::VectorXd SimulateEmgChannel(const GripParticipant& p, int channel, const Eigen::VectorXd& a, double fs, double scale,
                                   std::mt19937_64& rng) {
  std::normal_distribution<double> N(0, 1);
  const Eigen::Index n = a.size();
  // Motor-unit trains summed: Gaussian noise band-limited to the participant's band, which
  // fatigue slides down (the conduction velocity falls, so the whole spectrum compresses).
  const msk::TransferFunction band =
      msk::DesignButterworth(2, msk::FilterBand::kBandPass, fs, kBandLow * p.spectrum_scale * scale, kBandHigh * p.spectrum_scale * scale);
  Eigen::VectorXd white(n + 500);
  for (Eigen::Index k = 0; k < white.size(); ++k) white[k] = N(rng);
  Eigen::VectorXd carrier = msk::Lfilter(band, white).tail(n);  // the first 0.5 s settle the filter
  carrier /= std::sqrt(carrier.squaredNorm() / static_cast<double>(n));
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k) x[k] = p.baseline[channel] + p.gain[channel] * a[k] * carrier[k] + p.noise[channel] * N(rng);
  return x;
}

SimulatedGripSession SimulateGripSession(const GripSessionSpec& spec) {
  std::mt19937_64 rng(spec.seed);
  std::normal_distribution<double> N(0, 1);
  std::uniform_real_distribution<double> U(0, 1);
  SimulatedGripSession out;
  out.truth = DrawGripParticipant(rng, spec.participant);
  const GripParticipant& p = out.truth;
  msk::GripSession& s = out.session;
  s.participant = spec.participant;
  s.rest_from = 0.5;
  s.rest_to = std::min(3.0, spec.cue);
  // Thesis §5.3.2–5.3.3: 12 isometric trials then 6 exercise trials; the levels cycle 33, 66,
  // 100 % so that the 100 % trials spread over the session (the fatigue analysis compares the
  // first two with the last two).
  const double levels[3] = {0.33, 0.66, 1.0};
  const int n_trials = 18;
  // Planted outliers: an FDP electrode that slips during a strong squeeze (66 or 100 %).
  std::vector<int> iso;
  for (int k = 0; k < 12; ++k)
    if (levels[k % 3] > 0.5) iso.push_back(k);
  std::shuffle(iso.begin(), iso.end(), rng);
  out.outlier_trials.assign(iso.begin(), iso.begin() + std::clamp(spec.outliers, 0, static_cast<int>(iso.size())));
  std::sort(out.outlier_trials.begin(), out.outlier_trials.end());
  const int ns = static_cast<int>(std::lround(spec.duration * spec.emg_rate));
  const int nf = static_cast<int>(std::lround(spec.duration * spec.force_rate)) + 1;
  for (int k = 0; k < n_trials; ++k) {
    msk::GripTrial t;
    const bool exercise = k >= 12;
    t.kind = exercise ? msk::GripTrialKind::kExercise : msk::GripTrialKind::kIsometric;
    t.level = levels[k % 3];
    t.name = (exercise ? "exercise" : "isometric") + std::string(k + 1 < 10 ? "0" : "") + std::to_string(k + 1);
    t.cue = spec.cue;
    t.hold = spec.hold;
    t.emg_file = t.name + "_emg.sto";
    t.grip_file = t.name + "_grip.sto";
    // The force the participant holds without feedback, and the drive that produces it.
    const double held = std::min(1.0, t.level * (1 + spec.level_spread * N(rng)));
    out.realised_level.push_back(held);
    const double drive = p.grip.Activation(held);
    const double delay = 0.2 + 0.2 * U(rng), rise = 0.5 + 0.5 * U(rng);  // reaction and the ramp the thesis saw (§5.5.1)
    const double wobble_phase = 2 * M_PI * U(rng), move_phase = 2 * M_PI * U(rng);
    auto activation = [&](double time) {
      const double on = Ramp((time - t.cue - delay) / rise) * (1 - Ramp((time - t.cue - t.hold) / 0.3));
      double a = drive * (1 + 0.03 * std::sin(2 * M_PI * 0.5 * time + wobble_phase));
      if (exercise) a *= 1 + 0.08 * std::sin(2 * M_PI * 0.4 * time + move_phase);  // the reach loads the forearm
      return std::clamp(p.rest_activation + (std::min(a, 1.0) - p.rest_activation) * on, 0.0, 1.0);
    };
    Eigen::VectorXd a(ns);
    for (int i = 0; i < ns; ++i) a[i] = activation(i / spec.emg_rate);
    // Fatigue: the band slides down linearly over the session.
    const double scale = 1 - spec.fatigue * k / (n_trials - 1.0);
    t.emg.name = "emg";
    t.emg.labels = {s.fdp_channel, s.edc_channel};
    t.emg.time = Eigen::VectorXd::LinSpaced(ns, 0, (ns - 1) / spec.emg_rate);
    t.emg.values.resize(ns, 2);
    GripParticipant electrode = p;
    if (std::find(out.outlier_trials.begin(), out.outlier_trials.end(), k) != out.outlier_trials.end()) electrode.gain[0] *= 0.35;
    t.emg.values.col(0) = SimulateEmgChannel(electrode, 0, a, spec.emg_rate, scale, rng);
    t.emg.values.col(1) = SimulateEmgChannel(electrode, 1, (a * p.edc_ratio).cwiseMin(1.0), spec.emg_rate, scale, rng);
    // The dynamometer: the true force of the drive, ±1 N.
    t.grip.name = "grip";
    t.grip.labels = {"grip_force"};
    t.grip.time = Eigen::VectorXd::LinSpaced(nf, 0, (nf - 1) / spec.force_rate);
    t.grip.values.resize(nf, 1);
    for (int i = 0; i < nf; ++i) t.grip.values(i, 0) = std::max(0.0, p.mvc * p.grip.Force(activation(t.grip.time[i]))) + N(rng);
    s.trials.push_back(std::move(t));
  }
  return out;
}

void WriteGripSession(const SimulatedGripSession& sim, const std::string& folder) {
  namespace fs = std::filesystem;
  fs::create_directories(folder);
  msk::StagedOutputs out;
  for (const msk::GripTrial& t : sim.session.trials) {
    out.Stage((fs::path(folder) / t.emg_file).string(), [&t](std::ostream& o) { msk::WriteStorage(o, t.emg, 9); });
    out.Stage((fs::path(folder) / t.grip_file).string(), [&t](std::ostream& o) { msk::WriteStorage(o, t.grip); });
  }
  out.Stage((fs::path(folder) / "session.json").string(), [&](std::ostream& o) { msk::WriteGripSessionManifest(o, sim.session); });
  const GripParticipant& p = sim.truth;
  nlohmann::json j;
  j["note"] = "the simulator's truth: msk-emg session never reads it";
  j["participant"] = {{"id", p.id},
                      {"knee_force", p.grip.knee_force},
                      {"knee_activation", p.grip.knee_activation},
                      {"slope_low", p.grip.slope_low},
                      {"slope_high", p.grip.slope_high},
                      {"mvc_N", p.mvc},
                      {"gain_V", {p.gain[0], p.gain[1]}},
                      {"edc_ratio", p.edc_ratio},
                      {"baseline_V", {p.baseline[0], p.baseline[1]}},
                      {"noise_V", {p.noise[0], p.noise[1]}},
                      {"rest_activation", p.rest_activation},
                      {"spectrum_scale", p.spectrum_scale}};
  j["outlier_trials"] = nlohmann::json::array();
  for (int k : sim.outlier_trials) j["outlier_trials"].push_back(sim.session.trials[static_cast<size_t>(k)].name);
  j["realised_level"] = sim.realised_level;
  out.Stage((fs::path(folder) / "truth.json").string(), [j](std::ostream& o) { o << j.dump(2) << "\n"; });
  out.Commit();
}

GripParticipant ReadGripParticipant(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw msk::ParseError(path, "cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw msk::ParseError(path, std::string("not JSON: ") + e.what());
  }
  if (!j.contains("participant") || !j.at("participant").is_object()) throw msk::ParseError(path, "has no \"participant\" object");
  const auto& q = j.at("participant");
  GripParticipant p;
  try {
    p.id = q.at("id").get<std::string>();
    p.grip = {q.at("knee_force").get<double>(), q.at("knee_activation").get<double>(), q.at("slope_low").get<double>(),
              q.at("slope_high").get<double>()};
    p.mvc = q.at("mvc_N").get<double>();
    for (int c = 0; c < 2; ++c) {
      p.gain[c] = q.at("gain_V").at(static_cast<size_t>(c)).get<double>();
      p.baseline[c] = q.at("baseline_V").at(static_cast<size_t>(c)).get<double>();
      p.noise[c] = q.at("noise_V").at(static_cast<size_t>(c)).get<double>();
    }
    p.edc_ratio = q.at("edc_ratio").get<double>();
    p.rest_activation = q.at("rest_activation").get<double>();
    p.spectrum_scale = q.at("spectrum_scale").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw msk::ParseError(path, std::string("\"participant\": ") + e.what());
  }
  return p;
}

}  // namespace trial
