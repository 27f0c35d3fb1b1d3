#include "trial/analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "trial/hand_grip.hpp"
#include "trial/hand_load_files.hpp"
#include "trial/placement.hpp"
#include "trial/arm_model.hpp"
#include "trial/intent.hpp"
#include "trial/intent_training.hpp"
#include "trial/interaction.hpp"
#include "trial/manifest.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/envelope.hpp"
#include "msk/emg/grip_activation.hpp"
#include "msk/emg/grip_model.hpp"
#include "msk/io/grip_session_file.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/inverse_dynamics_run.hpp"
#include "msk/id/residual_cutoff.hpp"
#include "msk/ik/marker_ik.hpp"
#include "msk/ik/marker_ik_run.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"
#include "msk/model/model_edits.hpp"
#include "msk/so/held_activations.hpp"
#include "msk/so/static_optimization.hpp"
#include "msk/so/static_optimization_run.hpp"
#include "phri/align/cubic_spline.hpp"
#include "phri/handle/hand_load_trajectory.hpp"
#include "phri/robot/kinematics.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"

namespace {


phri::Transform Placement(const std::array<double, 6>& v) { return trial::PlacementFromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]); }

double Correlation(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::VectorXd x = a.array() - a.mean(), y = b.array() - b.mean();
  const double d = std::sqrt(x.squaredNorm() * y.squaredNorm());
  return d > 0 ? x.dot(y) / d : 0.0;
}

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

namespace trial {

TrialAnalysis AnalyseTrial(const std::string& manifest_path, const TrialAnalysisOptions& options) {
  const std::string& lowpass = options.lowpass;
  const bool free_thorax = options.free_thorax, handle_constraint = options.handle_constraint;
  const double handle_weight = options.handle_weight, intent_fraction = options.intent_fraction;
  const std::string& intent_model = options.intent_model;
  const std::string& intent_method = options.intent_method;
  const auto start = std::chrono::steady_clock::now();
  const trial::TrialManifest man = trial::ReadTrialManifest(manifest_path);
  if (options.arm_model.empty() && man.arm_model.empty())
    throw msk::ParseError(manifest_path, "the manifest names no arm model (\"models.arm\"): a robot-only recording; give --model");
  if (man.markers.empty()) throw msk::ParseError(manifest_path, "the manifest names no marker file (\"files.markers\"): a robot-only recording");
  // The model the trial was recorded with: the manifest's edits on the .osim.
  trial::TrialArmEdits edits;
  edits.hold_thorax = !free_thorax;
  edits.locked = man.locked;
  edits.placeholder_mass_properties = man.placeholder_mass_properties;
  const msk::Model arm = [&] {
    try {
      return trial::TrialArmModel(options.arm_model.empty() ? man.Path(man.arm_model) : options.arm_model, edits);
    } catch (const std::invalid_argument& e) {  // a locked coordinate the model does not have
      throw msk::ParseError(manifest_path, std::string("arm_edits: ") + e.what());
    }
  }();
  const phri::RobotModel robot = phri::ReadUrdf(man.Path(man.robot_model), man.base_link, man.tip_link);
  const phri::HandleDescription handle = phri::ReadHandle(man.Path(man.handle));
  std::ostringstream report;
  report << "# Trial report\n\nManifest: `" << manifest_path << "`.\n\nArm model: `" << (options.arm_model.empty() ? man.arm_model : options.arm_model) << "`"
         << (edits.hold_thorax ? ", thorax held" : ", thorax free");
  for (const auto& [c, v] : man.locked) report << ", " << c << " locked at " << v;
  if (man.placeholder_mass_properties >= 0)
    report << ", mass properties of the placeholder bodies (under 1 g: " << [&] {
      std::string n;
      for (const auto& b : msk::PlaceholderBodies(arm)) n += (n.empty() ? "" : ", ") + b;
      return n;
    }() << ") set to " << man.placeholder_mass_properties;
  report << ".\n\n";
  std::vector<std::pair<bool, std::string>> checks;

  // 1. The load on the hand from the robot's joints and the sensor's readings.
  const msk::Table joints = msk::ReadStorage(man.Path(man.robot_joints)), wrench = msk::ReadStorage(man.Path(man.wrench));
  Eigen::MatrixXd q_robot(joints.num_frames(), robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) {
    const int c = joints.FindColumn(robot.joints[static_cast<size_t>(j)].name);
    if (c < 0) throw msk::ParseError(man.Path(man.robot_joints), "no column for robot joint '" + robot.joints[static_cast<size_t>(j)].name + "'");
    q_robot.col(j) = joints.values.col(c);
  }
  Eigen::MatrixXd readings(wrench.num_frames(), 6);
  const char* wl[] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  for (int k = 0; k < 6; ++k) readings.col(k) = wrench.values.col(wrench.GetColumn(wl[k]));
  phri::HandLoadOptions hl;
  hl.X_GW = Placement(man.robot_in_ground);
  const phri::HandLoadTrajectory load = phri::CalcHandLoadTrajectory(robot, handle, joints.time, q_robot, wrench.time, readings, hl);
  const msk::Table load_table = trial::HandLoadTable(load.time, load.force, load.point, load.torque);
  msk::ExternalLoads spec;
  spec.name = "hand_load";
  spec.forces.push_back({"hand_load", man.hand_body, "ground", "ground", "hand_force_v", "hand_force_p", "hand_torque_", "", false});
  const msk::ExternalLoadSet loads(arm, spec, load_table, "hand load");
  report << "## Hand load\n\n" << load.time.size() << " robot samples (" << man.robot_rate << " Hz), wrench resampled from " << man.wrench_rate
         << " Hz; peak |F| " << Fmt("%.2f", load.force.rowwise().norm().maxCoeff()) << " N.\n";
  if (man.truth.count("hand_load")) {
    const msk::ExternalLoads ts = msk::ReadExternalLoads(man.Path(man.truth.at("hand_load")));
    const msk::Table truth = msk::ReadStorage(msk::ResolveExternalLoadsData(man.Path(man.truth.at("hand_load")), ts));
    // Compared where both clocks have a sample (every 40 ms for 100 and 125 Hz): in between,
    // the readings were interpolated onto the robot clock.
    double worst = 0;
    int common = 0;
    for (Eigen::Index k = 0; k < load.time.size(); ++k)
      for (int j = 0; j < truth.num_frames(); ++j)
        if (std::abs(truth.time[j] - load.time[k]) < 1e-9) {
          ++common;
          for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(load.force(k, a) - truth.values(j, a)));
        }
    if (common == 0) throw msk::ParseError(man.Path(man.truth.at("hand_load")), "no sample time in common with the robot clock");
    report << "Against the simulated load at the " << common << " common samples: worst force difference " << Fmt("%.3g", worst) << " N.\n";
    checks.push_back({worst <= 1e-6, "hand load within 1e-6 N of the simulated one: " + Fmt("%.3g", worst) + " N"});
  }

  // 2. Inverse kinematics from the markers.
  msk::MarkerTable trc = msk::ReadTrc(man.Path(man.markers));
  trc.ConvertUnits(msk::LengthUnit::kMetre);
  std::vector<msk::IkMarkerTask> tasks;
  for (int m = 0; m < static_cast<int>(arm.markers.size()); ++m)
    if (trc.FindMarker(arm.markers[static_cast<size_t>(m)].name) >= 0) tasks.push_back({m, 1.0});
  // The robot knows where the handle is: with the hand's pose in the sensor frame (a firm
  // grip, from the manifest) three points of the hand go where the robot puts them; without
  // it, the hand's Handle marker goes onto the grip point. A heavy weight, not the cameras'
  // noisy estimate.
  const int handle_marker = arm.FindMarker("Handle");
  msk::Model arm_ik = arm;
  std::vector<Eigen::Vector3d> hand_points;  // in the hand body
  std::vector<int> hand_tasks;               // their marker indices in arm_ik
  const int hand = arm.FindBody(man.hand_body);
  if (handle_constraint && handle_marker >= 0 && hand >= 0) {
    hand_points = trial::GripPoints(arm, handle_marker, man.has_hand_in_sensor);
    hand_tasks = trial::AddGripMarkers(arm_ik, hand, hand_points, "robot_grip_");
    for (const int m : hand_tasks) tasks.push_back({m, handle_weight});
  }
  const bool constrain = !hand_tasks.empty();
  msk::MarkerIk ik(arm_ik, tasks);
  const std::vector<int> ind = arm.IndependentCoordinates();
  const int nf = trc.num_frames();
  std::vector<Eigen::Matrix3Xd> hand_targets(static_cast<size_t>(nf), Eigen::Matrix3Xd(3, static_cast<Eigen::Index>(hand_points.size())));
  if (constrain) {
    const phri::NaturalCubicSpline qs(joints.time, q_robot);
    phri::RobotWorkspace rws(robot);
    Eigen::RowVectorXd qr(robot.num_joints());
    const phri::Transform X_S_hand = Placement(man.hand_in_sensor);
    for (int f = 0; f < nf; ++f) {
      qs.Evaluate(std::clamp(trc.time[f], joints.time[0], joints.time[joints.num_frames() - 1]), 0, qr);
      phri::CalcRobotKinematics(robot, rws, qr.transpose());
      const phri::Transform X_GS = hl.X_GW * rws.X_WE * handle.X_ES;
      for (size_t i = 0; i < hand_points.size(); ++i)
        hand_targets[static_cast<size_t>(f)].col(static_cast<Eigen::Index>(i)) =
            man.has_hand_in_sensor ? Eigen::Vector3d(X_GS * X_S_hand * hand_points[i]) : Eigen::Vector3d(X_GS * handle.grip_point);
    }
  }
  const msk::IkTrajectory ik_sol = msk::RunMarkerIk(ik, nf, arm.DefaultCoordinates(), static_cast<int>(arm_ik.markers.size()),
                                                    [&](int f, Eigen::Matrix3Xd& targets) {
                                                      for (const auto& t : tasks) {
                                                        if (t.marker >= static_cast<int>(arm.markers.size())) continue;
                                                        targets.col(t.marker) = trc.position(f, trc.FindMarker(arm.markers[static_cast<size_t>(t.marker)].name));
                                                      }
                                                      for (size_t i = 0; i < hand_tasks.size(); ++i)
                                                        targets.col(hand_tasks[i]) = hand_targets[static_cast<size_t>(f)].col(static_cast<Eigen::Index>(i));
                                                    });
  const Eigen::MatrixXd& Q = ik_sol.q;
  const int ik_failed = ik_sol.failed;
  report << "\n## Inverse kinematics\n\n" << nf << " frames, " << tasks.size() << " markers"
         << (constrain ? std::string(man.has_hand_in_sensor ? " and the hand's pose from the robot" : " and the Handle marker on the robot's grip point") +
                             " (weight " + Fmt("%g", handle_weight) + ")"
                       : std::string())
         << "; " << ik_failed
         << " frames not converged.\n";
  // The coordinates the later stages use: each independent coordinate low-passed (OpenSim's
  // filter), the dependent ones through their couplers.
  std::vector<double> cutoffs;
  const double dt = (trc.time[nf - 1] - trc.time[0]) / (nf - 1);
  for (const int c : ind) cutoffs.push_back(lowpass == "auto" ? msk::ChooseCutoffByResidual(Q.row(c).transpose(), dt).cutoff_hz : std::stod(lowpass));
  const msk::SmoothedCoordinates sm = msk::SmoothCoupledCoordinates(arm, trc.time, Q.transpose(), cutoffs);
  if (!man.truth.count("coordinates") && lowpass == "auto") {  // else the table below lists them
    report << "\nLow-pass cutoffs by residual analysis (Hz):";
    for (size_t i = 0; i < ind.size(); ++i) report << (i ? ", " : " ") << arm.coordinates[static_cast<size_t>(ind[i])].name << " " << Fmt("%.2f", cutoffs[i]);
    report << ".\n";
  }
  if (man.truth.count("coordinates")) {
    const msk::Table truth = msk::ReadStorage(man.Path(man.truth.at("coordinates")));
    const Eigen::MatrixXd QT = msk::CoordinatesFromTable(arm, truth);
    report << "\n| coordinate | RMS error, IK frames (deg) | low-pass cutoff (Hz) | RMS error, low-passed (deg) |\n|---|---|---|---|\n";
    double worst = 0;
    for (size_t i = 0; i < ind.size(); ++i) {
      const int c = ind[i];
      const double raw = std::sqrt((Q.row(c) - QT.row(c)).squaredNorm() / nf) * 180 / M_PI;
      const double used = std::sqrt((sm.q.col(c).transpose() - QT.row(c)).squaredNorm() / nf) * 180 / M_PI;
      worst = std::max(worst, used);
      report << "| " << arm.coordinates[static_cast<size_t>(c)].name << " | " << Fmt("%.3f", raw) << " | "
             << (cutoffs[i] > 0 ? Fmt("%.2f", cutoffs[i]) : std::string("none")) << " | " << Fmt("%.3f", used) << " |\n";
    }
    checks.push_back({worst <= 0.5, "IK RMS error <= 0.5 deg per independent coordinate (the low-passed coordinates ID and SO use): worst " +
                                        Fmt("%.3f", worst) + " deg"});
  }

  // 3. Inverse dynamics with the hand load.
  msk::InverseDynamics id(arm);
  msk::InverseDynamicsRunOptions id_run;
  id_run.hold_loads_at_ends = true;  // the markers may start or end a sample beyond the sensor
  const std::vector<int> all_frames = msk::FrameIndices({0, nf - 1});
  const Eigen::MatrixXd TAU = msk::RunInverseDynamics(id, sm, loads, all_frames, id_run);
  report << "\n## Inverse dynamics\n\nCoordinates low-passed "
         << (lowpass == "auto" ? std::string("at the cutoffs residual analysis chose (above)") : "at " + lowpass + " Hz") << "; the hand load applied to `"
         << man.hand_body << "`.\n";
  if (man.truth.count("inverse_dynamics")) {
    const msk::Table truth = msk::ReadStorage(man.Path(man.truth.at("inverse_dynamics")));
    report << "\n| coordinate | RMS error (N m) | % of the true range |\n|---|---|---|\n";
    double worst = 0;
    for (const int c : ind) {
      const int col = truth.GetColumn(msk::GeneralizedForceLabel(arm, c));
      const Eigen::VectorXd tr = truth.values.col(col);
      const double range = tr.maxCoeff() - tr.minCoeff(), rms = std::sqrt((TAU.col(c) - tr).squaredNorm() / nf);
      const double pct = range > 0 ? 100 * rms / range : 0;
      worst = std::max(worst, pct);
      report << "| " << arm.coordinates[static_cast<size_t>(c)].name << " | " << Fmt("%.3f", rms) << " | " << Fmt("%.1f", pct) << " |\n";
    }
    checks.push_back({worst <= 2, "ID RMS error <= 2 % of each coordinate's range: worst " + Fmt("%.1f", worst) + " %"});
  }

  // 4. EMG envelopes, and the FDP/EDC activation from the participant's calibration session:
  //    the trial's own range-normalised FDP (the thesis' choice, §5.3.6) or the grip force
  //    through the participant's grip model; frame by frame.
  msk::Table emg_env, emg;
  if (!man.emg.empty()) {
    emg = msk::ReadStorage(man.Path(man.emg));
    emg_env.name = "emg_envelopes";
    emg_env.labels = emg.labels;
    emg_env.time = emg.time;
    emg_env.values.resize(emg.num_frames(), emg.num_columns());
    for (int c = 0; c < emg.num_columns(); ++c) {
      const Eigen::VectorXd env = msk::LinearEnvelope(emg.values.col(c), man.emg_rate);
      emg_env.values.col(c) = env / std::max(env.maxCoeff(), 1e-12);
    }
  }
  const std::string calibration_file = !options.grip_calibration.empty() ? options.grip_calibration : man.grip_calibration.empty() ? "" : man.Path(man.grip_calibration);
  msk::Table held_table;  // per marker frame, the FDP/EDC activation held
  if (!calibration_file.empty()) {
    const msk::GripCalibrationFile cal = msk::ReadGripCalibration(calibration_file);
    msk::Table source;  // the activation at the source's own samples
    std::string how;
    if (options.grip_source == "force") {
      if (man.grip.empty()) throw msk::ParseError(manifest_path, "--grip-source force needs the trial's grip force (files.grip)");
      source = msk::ReadStorage(man.Path(man.grip));
      if (source.num_columns() < 1) throw msk::ParseError(man.Path(man.grip), "has no grip-force column");
      source.values = msk::GripActivationFromForce(source.values.col(0), cal.force, cal.model);
      source.labels = {"activation"};
      how = "the grip force (" + man.grip + ") range-normalised with the session's force range and turned into activation by the participant's grip model";
    } else {
      if (man.emg.empty()) throw msk::ParseError(manifest_path, "the FDP/EDC activation from sEMG needs the trial's sEMG (files.emg)");
      const int col = emg.FindColumn(cal.fdp_channel);
      if (col < 0) throw msk::ParseError(man.Path(man.emg), "has no channel '" + cal.fdp_channel + "' (the calibration's FDP channel)");
      source.time = emg.time;
      source.labels = {"activation"};
      source.values = msk::GripActivationFromEmg(emg.values.col(col), man.emg_rate, cal.fdp, cal.options);
      how = "the trial's " + cal.fdp_channel + " sEMG (0.25 s RMS) range-normalised with the session's range (thesis §5.3.6)";
    }
    held_table.name = "grip activation";
    held_table.labels = kGripMuscles;
    held_table.time = trc.time;
    held_table.values.resize(trc.num_frames(), static_cast<Eigen::Index>(kGripMuscles.size()));
    for (int f = 0; f < trc.num_frames(); ++f) held_table.values.row(f).setConstant(source.ValueAt(0, trc.time[f]));
    report << "\n## Grip\n\nFDP/EDC activation per frame from " << how << "; calibration " << calibration_file << " (participant "
           << (cal.participant.empty() ? "unnamed" : cal.participant) << "). Mean " << Fmt("%.3f", held_table.values.col(0).mean()) << ", range "
           << Fmt("%.3f", held_table.values.col(0).minCoeff()) << "–" << Fmt("%.3f", held_table.values.col(0).maxCoeff()) << ".\n";
  } else {
    report << "\n## Grip\n\nNo grip calibration (--grip-calibration or the manifest's grip_calibration): FDP/EDC are solved by SO like the "
              "other muscles.\n";
  }

  // 5. Static optimisation with the forearm muscles held at the grip estimate.
  msk::StaticOptimizationOptions so_options;
  so_options.force_model = msk::SoForceModel::kIdeal;
  for (const int c : ind) so_options.reserves.push_back({c, 1.0});
  msk::StaticOptimizer so(arm, so_options);
  const msk::HeldActivations held =
      held_table.num_frames() == 0 ? msk::HeldActivations() : msk::HeldActivations(held_table, so.actuator_names(), calibration_file);
  msk::SoRunOptions so_run;
  so_run.held = &held;
  const msk::SoTrajectory sol = msk::RunStaticOptimization(so, sm, TAU, all_frames, so_run);
  const int so_failed = sol.failed;
  msk::Table act;
  act.name = "Static Optimization";
  act.labels = so.actuator_names();
  act.time = trc.time;
  act.values = sol.activation;
  report << "\n## Static optimisation\n\nThesis formulation, ideal muscles, " << (held.empty() ? "nothing held" : "FDP/EDC held") << "; "
         << so_failed << " frames not solved.\n";
  if (man.truth.count("activation")) {
    const msk::Table truth = msk::ReadStorage(man.Path(man.truth.at("activation")));
    if (!held.empty()) {
      // The activation held against the simulator's true FDP/EDC drive, frame by frame.
      double ss = 0;
      int count = 0;
      for (const std::string& m : kGripMuscles) {
        const int b = truth.FindColumn(m);
        if (b < 0) continue;
        for (int f = 0; f < trc.num_frames(); ++f, ++count) ss += std::pow(held_table.values(f, 0) - truth.ValueAt(b, trc.time[f]), 2);
      }
      const int fdp = truth.FindColumn(kGripMuscles[0]);
      if (count > 0 && fdp >= 0) {
        Eigen::VectorXd y(trc.num_frames());
        for (int f = 0; f < trc.num_frames(); ++f) y[f] = truth.ValueAt(fdp, trc.time[f]);
        const double rmse = std::sqrt(ss / count), rho = Correlation(held_table.values.col(0), y);
        report << "\nFDP/EDC activation held against the simulator's true drive: RMS error " << Fmt("%.4f", rmse) << ", correlation "
               << Fmt("%.3f", rho) << " (truth mean " << Fmt("%.3f", y.mean()) << ").\n";
        checks.push_back({rmse <= 0.05, "FDP/EDC activation within 0.05 RMS of the truth: " + Fmt("%.4f", rmse) + ", correlation " + Fmt("%.3f", rho)});
      }
    }
    report << "\n| muscle | correlation with the truth | mean activation (ours / truth) |\n|---|---|---|\n";
    double worst = 1;
    for (const char* m : {"DELT1", "DELT2", "DELT3", "SUPSP", "INFSP", "SUBSC", "PECM1", "TRIlong", "TRIlat", "BIClong", "BICshort", "BRA"}) {
      const int a = act.FindColumn(m), b = truth.FindColumn(m);
      if (a < 0 || b < 0) continue;
      const Eigen::VectorXd x = act.values.col(a), y = truth.values.col(b);
      const bool active = y.maxCoeff() - y.minCoeff() > 0.01;  // a muscle that does something in this reach
      const double rho = Correlation(x, y);
      if (active) worst = std::min(worst, rho);
      report << "| " << m << " | " << (active ? Fmt("%.3f", rho) : std::string("(inactive)")) << " | " << Fmt("%.3f", x.mean()) << " / "
             << Fmt("%.3f", y.mean()) << " |\n";
    }
    checks.push_back({worst >= 0.95, "SO activations correlate >= 0.95 with the truth (active shoulder and elbow muscles): worst " + Fmt("%.3f", worst)});
  }
  if (emg_env.num_frames() > 0) {
    report << "\n| EMG channel | correlation of its envelope with our activation |\n|---|---|\n";
    const std::map<std::string, std::string> muscle = {{"BIC", "BIClong"}, {"TRI", "TRIlong"}, {"DELT1", "DELT1"}, {"DELT2", "DELT2"}, {"DELT3", "DELT3"}};
    for (int c = 0; c < emg_env.num_columns(); ++c) {
      const auto it = muscle.find(emg_env.labels[static_cast<size_t>(c)]);
      if (it == muscle.end()) continue;
      Eigen::VectorXd env(nf);
      for (int f = 0; f < nf; ++f) env[f] = emg_env.ValueAt(c, trc.time[f]);
      report << "| " << it->first << " | " << Fmt("%.3f", Correlation(env, act.values.col(act.GetColumn(it->second)))) << " |\n";
    }
  }
  // 6. Intent: the model sees the first part of the handle's movement and generates the rest.
  msk::Table intent;
  if (!intent_model.empty()) {
    const phri::PhripModelFile model = phri::ReadPhripModel(intent_model);
    const trial::TrialInteraction inter = trial::ReadTrialInteraction(man);
    const auto what = ParseIntentMethod(intent_method);
    const trial::TrialIntent r =
        trial::InferTrialIntent(phri::Phrip(model.demonstrations, model.options), model, inter, intent_fraction, what, options.intent_samples);
    intent = trial::TrialIntentTable(r, inter.time[0], model.options.dmp.rate, static_cast<int>(inter.time.size()));
    report << "\n## Intent\n\n`" << intent_model << "` (" << model.demonstrations.size() << " demonstrations), method " << intent_method << ": "
           << r.observed << " of " << inter.time.size() << " movement samples observed (" << Fmt("%.0f", 100 * intent_fraction)
           << " %), estimated phase " << Fmt("%.2f", r.phase) << ".\n\n| | continuation RMSE (mm) |\n|---|---|\n| inferred | "
           << Fmt("%.1f", 1e3 * r.rmse) << " |\n| prior mean (baseline) | " << Fmt("%.1f", 1e3 * r.prior_rmse) << " |\n\nThe inferred end is "
           << Fmt("%.1f", 1e3 * r.endpoint_error) << " mm from where the handle ended.\n";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report << "\n## Checks\n\n";
  for (const auto& [ok, what] : checks) report << "- " << (ok ? "PASS" : "FAIL") << " — " << what << "\n";
  report << "\nAnalysed in " << Fmt("%.2f", seconds) << " s.\n";


  TrialAnalysis out;
  out.hand_body = man.hand_body;
  out.hand_load = load_table;
  out.coordinates = msk::TableFromCoordinates(arm, trc.time, Q, true);
  out.coordinates.name = "Coordinates";
  out.generalized_forces.name = "Inverse Dynamics";
  for (int c = 0; c < arm.num_coordinates(); ++c) out.generalized_forces.labels.push_back(msk::GeneralizedForceLabel(arm, c));
  out.generalized_forces.time = trc.time;
  out.generalized_forces.values = TAU;
  out.activations = act;
  out.emg_envelopes = emg_env;
  out.intent = intent;
  out.report = report.str();
  out.checks = checks;
  out.ik_failed = ik_failed;
  out.so_failed = so_failed;
  out.seconds = seconds;
  return out;
}

}  // namespace trial
