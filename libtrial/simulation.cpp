#include "trial/simulation.hpp"

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "trial/grip_session_simulation.hpp"
#include "trial/hand_grip.hpp"
#include "trial/hand_load_files.hpp"
#include "trial/arm_model.hpp"
#include "trial/manifest.hpp"
#include "msk/emg/butterworth.hpp"
#include "msk/emg/grip_model.hpp"
#include "msk/emg/linear_filter.hpp"
#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/inverse_dynamics_run.hpp"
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
#include "phri/handle/hand_wrench.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/mp/intent_evaluation.hpp"
#include "phri/robot/endpoint_motion.hpp"
#include "phri/robot/kinematics.hpp"

namespace trial {
namespace {

constexpr double kRest = 0.25;  // s of stillness before and after the reach
constexpr double kHandTolerance = 1e-3;  // m: how far the simulated hand may be from the grip point

// The reach's duration by Fitts' law, T = a + b·ID with ID = log2(2D/W) (seed eq 2.1).
double FittsDuration(const TrialSpec& s) { return s.fitts_a + s.fitts_b * std::log2(2 * s.distance / s.width); }

// What the thesis' timing of a movement (§4.5: from when the hand first moves faster than
// 2.5 cm/s to when it last does) measures of a minimum-jerk reach of duration T over D: with
// speed (D/T)·30τ²(1 − τ)², the crossings are at τ_c and 1 − τ_c where 30τ_c²(1 − τ_c)² =
// v_th T/D, so the span is T (1 − 2τ_c) — about 0.75 T for the thesis' reaches. The manifest's
// truth carries it, as movement_time_s, for phri-assess fitts --manifests to be checked against.
constexpr double kStartSpeed = 0.025;  // m/s
double MinimumJerkSpan(double T, double D) {
  const double c = kStartSpeed * T / (30 * D);  // τ²(1 − τ)² at the crossing
  if (c >= 1.0 / 16) return 0;                  // never faster than the threshold (the peak, τ = ½: 1/16)
  const double tau = 0.5 - std::sqrt(0.25 - std::sqrt(c));  // τ(1 − τ) = √c, the root below ½
  return T * (1 - 2 * tau);
}

}  // namespace

std::string SimulateTrial(const TrialSpec& s) {
  const phri::RobotModel robot = phri::ReadUrdf(s.robot_model, "base", "right_hand");
  const phri::HandleDescription handle = phri::ReadHandle(s.handle);
  const msk::Model arm = trial::TrialArmModel(s.arm_model, s.arm_edits);
  if (static_cast<int>(s.home.size()) != robot.num_joints()) throw std::invalid_argument("--home needs one angle per robot joint");
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> N01(0, 1);

  // 1. The intended path of the hand (the grip point), minimum jerk along a straight reach:
  //    `direction` in the horizontal plane, `elevation` above it.
  const double T = FittsDuration(s), total = kRest + T + kRest, dt = 1e-3;
  const int n = static_cast<int>(std::lround(total / dt)) + 1;
  const double phi = s.direction * M_PI / 180, el = s.elevation * M_PI / 180;
  const Eigen::Vector3d reach(std::cos(el) * std::cos(phi), std::cos(el) * std::sin(phi), std::sin(el));
  Eigen::MatrixXd path(n, 3);
  for (int k = 0; k < n; ++k) {
    const double tau = std::clamp((k * dt - kRest) / T, 0.0, 1.0), sm = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
    path.row(k) = s.distance * sm * reach.transpose();
  }
  // 2. The robot follows it (orientation held), at 1 kHz; speeds and accelerations by differences.
  const Eigen::VectorXd home = Eigen::Map<const Eigen::VectorXd>(s.home.data(), static_cast<Eigen::Index>(s.home.size()));
  const Eigen::MatrixXd q = phri::RobotJointPath(robot, home, path);
  // The robot reports its joints at 100 Hz; between samples (and for speeds and accelerations)
  // its motion is the natural cubic spline through them — the same reconstruction msk-trial
  // and phri-robot hand-load make, so that the simulated readings and the recovered hand load
  // describe one motion.
  const double marker_rate = 125, robot_rate = 100;
  const int every_marker = static_cast<int>(std::lround(1 / (marker_rate * dt))), every_robot = static_cast<int>(std::lround(1 / (robot_rate * dt)));
  std::vector<int> rk;
  for (int k = 0; k < n; k += every_robot) rk.push_back(k);
  Eigen::VectorXd robot_time(static_cast<Eigen::Index>(rk.size()));
  Eigen::MatrixXd robot_q(static_cast<Eigen::Index>(rk.size()), q.cols());
  for (size_t i = 0; i < rk.size(); ++i) {
    robot_time[static_cast<Eigen::Index>(i)] = rk[i] * dt;
    robot_q.row(static_cast<Eigen::Index>(i)) = q.row(rk[i]);
  }
  const phri::NaturalCubicSpline q_spline(robot_time, robot_q);
  std::vector<int> frames;  // 1 kHz indices of the 125 Hz samples (markers, wrench) inside the robot's span
  for (int k = 0; k < n && k * dt <= robot_time[robot_time.size() - 1] + 1e-12; k += every_marker) frames.push_back(k);
  const int nf = static_cast<int>(frames.size());
  // 3. The hand pushes the handle so that the admittance law moves it at the path's speed,
  //    f = ẋ / K_a at the grip point; the sensor reads that through the handle's dynamics.
  phri::RobotWorkspace ws(robot);
  const Eigen::Vector3d g_W = robot.gravity;
  Eigen::MatrixXd grip_W(nf, 3), hand_force_W(nf, 3), reading(nf, 6);
  std::vector<phri::Transform> X_WS(static_cast<size_t>(nf));
  Eigen::RowVectorXd qs(q.cols()), vs(q.cols()), as(q.cols());
  for (int f = 0; f < nf; ++f) {
    const double t = frames[static_cast<size_t>(f)] * dt;
    q_spline.Evaluate(t, 0, qs);
    q_spline.Evaluate(t, 1, vs);
    q_spline.Evaluate(t, 2, as);
    const phri::FrameMotion em = phri::CalcEndpointMotion(robot, ws, qs.transpose(), vs.transpose(), as.transpose());
    const phri::HandleState hs = phri::CalcHandleState(handle, ws.X_WE, em);
    const Eigen::Vector3d G = hs.X_WS * handle.grip_point;
    const phri::FrameMotion gm = phri::ShiftFrameMotion(hs.motion, G - hs.X_WS.translation());
    phri::Wrench hand;
    hand.force = gm.v / s.admittance_gain;
    hand.point = G;
    grip_W.row(f) = G.transpose();
    X_WS[static_cast<size_t>(f)] = hs.X_WS;
    hand_force_W.row(f) = hand.force.transpose();
    reading.row(f) = phri::SensorReadingFromHandWrench(handle, hs, hand, g_W).transpose();
  }
  // 4. Where the person sits: the hand's Handle marker at a comfortable posture is the grip
  //    point at the start; the robot's z (up) is the arm model's y, its x is x.
  Eigen::VectorXd q_nom = arm.DefaultCoordinates();
  const std::map<std::string, double> nominal = {{"elv_angle", 1.2}, {"shoulder_elv", 0.7}, {"shoulder_rot", 0.2}, {"elbow_flexion", 1.5},
                                                 {"pro_sup", 0.3}, {"deviation", 0}, {"flexion", 0}};
  // A coordinate the trial model locks stays at its locked value (seed §5.3.6: the distal joints
  // held at the experiment's posture).
  for (const auto& [c, v] : nominal)
    if (!arm.coordinates[static_cast<size_t>(arm.GetCoordinate(c))].locked) q_nom[arm.GetCoordinate(c)] = v;
  msk::ApplyCouplers(arm, q_nom);
  msk::KinematicsWorkspace kw(arm);
  msk::CalcBodyPoses(arm, kw, q_nom);
  Eigen::Matrix3Xd markers(3, static_cast<Eigen::Index>(arm.markers.size()));
  msk::CalcMarkerPositions(arm, kw, markers);
  const int handle_marker = arm.GetMarker("Handle");
  phri::Transform X_GW = phri::Transform::Identity();
  X_GW.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // columns: robot x → x, y → −z, z → y
  X_GW.translation() = markers.col(handle_marker) - X_GW.linear() * grip_W.row(0).transpose();
  // 5. The arm follows the handle (the Handle marker on the grip point), thorax fixed, the
  //    redundancy resolved toward the comfortable posture; at the marker rate.
  // A firm grip: the hand keeps the pose it has in the sensor frame at the start (at the
  // comfortable posture), so the handle's pose sets the hand's — three points of the hand (the
  // Handle marker and two more 5 cm along the hand's x and y) follow the handle. Shoulder and
  // elbow take the reach; the elbow's swivel is resolved toward the comfortable posture.
  const int hand = arm.GetBody("hand");
  const phri::Transform X_S_hand = (X_GW * X_WS[0]).inverse() * kw.X_GB[static_cast<size_t>(hand)];
  msk::Model arm_ik = arm;
  const std::vector<Eigen::Vector3d> grip_points = trial::GripPoints(arm, handle_marker, s.firm_grip);
  std::vector<msk::IkMarkerTask> grip_tasks;
  for (const int m : trial::AddGripMarkers(arm_ik, hand, grip_points, "grip_")) grip_tasks.push_back({m, 1.0});
  std::vector<msk::IkCoordinateTask> posture;
  for (const auto& [c, v] : nominal) {
    if (arm.coordinates[static_cast<size_t>(arm.GetCoordinate(c))].locked) continue;
    // Without a firm grip the forearm and wrist are held near neutral (the handle is vertical).
    const bool distal = c == "pro_sup" || c == "deviation" || c == "flexion";
    posture.push_back({arm.GetCoordinate(c), distal && !s.firm_grip ? 1e-1 : 1e-5, v});
  }
  msk::MarkerIk ik(arm_ik, grip_tasks, posture);
  Eigen::VectorXd tm(nf);
  for (int f = 0; f < nf; ++f) tm[f] = frames[static_cast<size_t>(f)] * dt;
  double worst_hand = 0;
  msk::IkRunOptions ik_run;
  ik_run.on_frame = [&](int f, const msk::IkFrameResult& r, const Eigen::VectorXd& qa) {
    worst_hand = std::max(worst_hand, r.max_error);
    // A reach out of the arm's workspace would make a truth that is not a motion of a hand on
    // the handle (the posture jumps once a joint reaches its limit): refuse it.
    if (r.max_error > kHandTolerance) {
      std::string at_limit;
      for (const int c : arm.IndependentCoordinates()) {
        const msk::Coordinate& cd = arm.coordinates[static_cast<size_t>(c)];
        if (qa[c] <= cd.range_min + 1e-6 || qa[c] >= cd.range_max - 1e-6) at_limit += (at_limit.empty() ? "" : ", ") + cd.name;
      }
      std::ostringstream m;
      m << "the arm cannot follow the handle: the hand is " << 1e3 * r.max_error << " mm from it at t = " << tm[f] << " s"
        << (at_limit.empty() ? std::string() : " (at the end of its range: " + at_limit + ")")
        << "; the reach leaves the arm's workspace, try a shorter --distance or another --direction"
        << (s.firm_grip ? " (a firm grip also asks the arm to keep the hand's orientation: " + std::to_string(arm.IndependentCoordinates().size()) +
                              " free coordinates for 6 hand degrees of freedom)"
                        : std::string());
      throw std::invalid_argument(m.str());
    }
  };
  const msk::IkTrajectory ik_sol = msk::RunMarkerIk(
      ik, nf, q_nom, static_cast<int>(arm_ik.markers.size()),
      [&](int f, Eigen::Matrix3Xd& target) {
        const phri::Transform X_G_hand = X_GW * X_WS[static_cast<size_t>(f)] * X_S_hand;
        for (size_t i = 0; i < grip_points.size(); ++i)
          target.col(grip_tasks[i].marker) = s.firm_grip ? Eigen::Vector3d(X_G_hand * grip_points[i]) : Eigen::Vector3d(X_GW * Eigen::Vector3d(grip_W.row(f).transpose()));
      },
      ik_run);
  const Eigen::MatrixXd& Q = ik_sol.q;
  // 6. Markers with noise.
  msk::MarkerTable trc;
  trc.source_name = "markers.trc";
  trc.data_rate = trc.camera_rate = trc.orig_data_rate = marker_rate;
  trc.orig_num_frames = nf;
  trc.units = msk::LengthUnit::kMillimetre;
  for (const auto& mk : arm.markers) trc.marker_names.push_back(mk.name);
  trc.time = tm;
  trc.positions.resize(nf, 3 * static_cast<Eigen::Index>(arm.markers.size()));
  for (int f = 0; f < nf; ++f) {
    trc.frame_numbers.push_back(f + 1);
    msk::CalcBodyPoses(arm, kw, Q.col(f));
    msk::CalcMarkerPositions(arm, kw, markers);
    for (Eigen::Index m = 0; m < markers.cols(); ++m)
      for (int a = 0; a < 3; ++a) trc.positions(f, 3 * m + a) = 1e3 * (markers(a, m) + s.marker_noise * N01(rng));
  }
  // 7. The true load on the hand, in the arm's ground, at the marker rate.
  Eigen::MatrixXd lf(nf, 3), lp(nf, 3), lt = Eigen::MatrixXd::Zero(nf, 3);
  for (int f = 0; f < nf; ++f) {
    lf.row(f) = (X_GW.linear() * -hand_force_W.row(f).transpose()).transpose();  // the handle pushes back
    lp.row(f) = (X_GW * Eigen::Vector3d(grip_W.row(f).transpose())).transpose();
  }
  const msk::Table load_table = trial::HandLoadTable(tm, lf, lp, lt);
  // 8. Truth: inverse dynamics and static optimisation (thesis formulation, ideal muscles,
  //    the forearm flexors and extensors held at the participant's grip drive) on the true
  //    motion. The drive that holds the instructed grip through the participant's own grip
  //    relation, tightened while the arm moves (+10 % at the reach's peak speed) and wavering
  //    (±5 % at 0.6 Hz); FDP and EDC co-contract at it (thesis §5.3.6).
  const GripParticipant participant = s.participant.empty() ? GripParticipant{} : ReadGripParticipant(s.participant);
  const double drive = participant.grip.Activation(std::clamp(s.grip_level, 0.0, 1.0));
  const double waver_phase = 2 * M_PI * std::uniform_real_distribution<double>(0, 1)(rng);
  auto grip_drive = [&](double t) {
    const double tau = std::clamp((t - kRest) / T, 0.0, 1.0), bump = std::sin(M_PI * tau) * std::sin(M_PI * tau);
    return std::clamp(drive * (1 + 0.1 * bump + 0.05 * std::sin(2 * M_PI * 0.6 * t + waver_phase)), 0.0, 1.0);
  };
  msk::Table held_table;
  held_table.name = "truth grip drive";
  held_table.labels = trial::kGripMuscles;
  held_table.time = tm;
  held_table.values.resize(nf, static_cast<Eigen::Index>(trial::kGripMuscles.size()));
  for (int f = 0; f < nf; ++f) held_table.values.row(f).setConstant(grip_drive(tm[f]));
  msk::ExternalLoads spec;
  spec.name = "hand_load";
  spec.forces.push_back({"hand_load", "hand", "ground", "ground", "hand_force_v", "hand_force_p", "hand_torque_", "", false});
  const msk::ExternalLoadSet loads(arm, spec, load_table, "truth hand load");
  const msk::SmoothedCoordinates sm = msk::SmoothCoordinates(tm, Q.transpose(), -1);
  msk::InverseDynamics id(arm);
  msk::StaticOptimizationOptions so_options;
  so_options.force_model = msk::SoForceModel::kIdeal;
  // Weak reserves (1 N·m per unit) on every free coordinate: with the forearm muscles held, a
  // small wrist torque can be out of the others' reach; the reserves take it at a high cost.
  for (const int c : arm.IndependentCoordinates()) so_options.reserves.push_back({c, 1.0});
  msk::StaticOptimizer so(arm, so_options);
  const msk::HeldActivations held(held_table, so.actuator_names(), "the simulated grip drive");
  msk::Table tid, tact;
  tid.name = "Inverse Dynamics";
  tact.name = "Static Optimization";
  for (int c = 0; c < arm.num_coordinates(); ++c) tid.labels.push_back(msk::GeneralizedForceLabel(arm, c));
  tact.labels = so.actuator_names();
  tid.time = tact.time = tm;
  const std::vector<int> all_frames = msk::FrameIndices({0, nf - 1});
  tid.values = msk::RunInverseDynamics(id, sm, loads, all_frames);
  msk::SoRunOptions so_run;
  so_run.held = &held;
  const msk::SoTrajectory sol = msk::RunStaticOptimization(so, sm, tid.values, all_frames, so_run);
  const int unsolved = sol.failed;
  tact.values = sol.activation;
  // 9. sEMG at 1 kHz: band-limited (20–450 Hz) noise scaled by activation, plus a baseline;
  //    FDP and EDC on the participant's electrodes (trial/grip_session_simulation.hpp), so that
  //    the calibration session's ranges apply. And the grip force from the participant's
  //    relation.
  const msk::TransferFunction band = msk::DesignButterworth(4, msk::FilterBand::kBandPass, 1000, 20, 450);
  const std::vector<std::pair<std::string, std::string>> channels = {{"FDP", "FDPM"}, {"EDC", "EDCM"}, {"BIC", "BIClong"}, {"TRI", "TRIlong"},
                                                                     {"DELT1", "DELT1"}, {"DELT2", "DELT2"}, {"DELT3", "DELT3"}};
  msk::Table emg, grip_table;
  emg.name = "emg";
  emg.time = Eigen::VectorXd::LinSpaced(n, 0, (n - 1) * dt);
  emg.values.resize(n, static_cast<Eigen::Index>(channels.size()));
  Eigen::VectorXd drive_1k(n);
  for (int k = 0; k < n; ++k) drive_1k[k] = grip_drive(k * dt);
  for (size_t c = 0; c < channels.size(); ++c) {
    emg.labels.push_back(channels[c].first);
    if (c < 2) {  // FDP, EDC
      const Eigen::VectorXd a = c == 0 ? drive_1k : Eigen::VectorXd((drive_1k * participant.edc_ratio).cwiseMin(1.0));
      emg.values.col(static_cast<Eigen::Index>(c)) = SimulateEmgChannel(participant, static_cast<int>(c), a, 1000, 1.0, rng);
      continue;
    }
    const int col = tact.FindColumn(channels[c].second);
    Eigen::VectorXd white(n);
    for (int k = 0; k < n; ++k) white[k] = N01(rng);
    Eigen::VectorXd carrier = msk::Lfilter(band, white);
    carrier /= std::sqrt(carrier.squaredNorm() / n);
    for (int k = 0; k < n; ++k) {
      const double t = k * dt;
      const Eigen::Index f = std::min<Eigen::Index>(static_cast<Eigen::Index>(t * marker_rate), nf - 1);
      emg.values(k, static_cast<Eigen::Index>(c)) = 1e-3 * tact.values(f, col) * carrier[k] + 5e-6 * N01(rng);  // V
    }
  }
  grip_table.name = "grip";
  grip_table.labels = {"grip_force"};
  grip_table.time = tm;
  grip_table.values.resize(nf, 1);
  for (int f = 0; f < nf; ++f) grip_table.values(f, 0) = std::max(0.0, participant.mvc * participant.grip.Force(grip_drive(tm[f]))) + N01(rng);  // ±1 N
  // 10. Robot clock and the sensor clock.
  msk::Table joints, wrench;
  joints.name = "robot_joints";
  wrench.name = "wrench";
  for (int j = 0; j < robot.num_joints(); ++j) joints.labels.push_back(robot.joints[static_cast<size_t>(j)].name);
  wrench.labels = {"fx", "fy", "fz", "tx", "ty", "tz"};
  joints.time.resize(static_cast<Eigen::Index>(rk.size()));
  joints.values.resize(static_cast<Eigen::Index>(rk.size()), robot.num_joints());
  for (size_t i = 0; i < rk.size(); ++i) {
    joints.time[static_cast<Eigen::Index>(i)] = rk[i] * dt;
    joints.values.row(static_cast<Eigen::Index>(i)) = q.row(rk[i]);
  }
  wrench.time = tm;
  wrench.values.resize(nf, 6);
  wrench.values = reading;
  // 11. Files and the manifest, all or nothing.
  std::filesystem::create_directories(s.output);
  auto out_path = [&](const std::string& name) { return (std::filesystem::path(s.output) / name).string(); };
  trial::TrialManifest man;
  man.arm_model = std::filesystem::absolute(s.arm_model).string();
  man.robot_model = std::filesystem::absolute(s.robot_model).string();
  man.handle = std::filesystem::absolute(s.handle).string();
  man.markers = "markers.trc";
  man.robot_joints = "robot_joints.sto";
  man.wrench = "wrench.sto";
  man.emg = "emg.sto";
  man.grip = "grip.sto";
  man.marker_rate = marker_rate;
  man.robot_rate = robot_rate;
  man.wrench_rate = marker_rate;
  man.emg_rate = 1000;
  const Eigen::Vector3d rpy = X_GW.linear().eulerAngles(2, 1, 0).reverse();  // roll pitch yaw (Z-Y-X)
  man.robot_in_ground = {X_GW.translation().x(), X_GW.translation().y(), X_GW.translation().z(), rpy[0], rpy[1], rpy[2]};
  const Eigen::Vector3d hrpy = X_S_hand.linear().eulerAngles(2, 1, 0).reverse();
  man.hand_in_sensor = {X_S_hand.translation().x(), X_S_hand.translation().y(), X_S_hand.translation().z(), hrpy[0], hrpy[1], hrpy[2]};
  man.has_hand_in_sensor = s.firm_grip;
  man.participant = !s.participant_id.empty() ? s.participant_id : participant.id;
  man.distance = s.distance;
  man.width = s.width;
  man.locked = s.arm_edits.locked;
  man.placeholder_mass_properties = s.arm_edits.placeholder_mass_properties;
  man.truth = {{"coordinates", "truth_coordinates.mot"}, {"inverse_dynamics", "truth_id.sto"}, {"activation", "truth_activation.sto"},
               {"hand_load", "truth_hand_load_ExternalLoads.xml"}};
  man.truth_values = {{"grip_activation", drive}, {"marker_noise_m", s.marker_noise}, {"distance_m", s.distance}, {"width_m", s.width},
                      {"duration_s", T}, {"movement_time_s", MinimumJerkSpan(T, s.distance)}, {"admittance_gain", s.admittance_gain}};
  const msk::Table truth_q = msk::TableFromCoordinates(arm, tm, Q, true);
  msk::StagedOutputs out;
  out.Stage(out_path("markers.trc"), [&](std::ostream& o) { msk::WriteTrc(o, trc); });
  out.Stage(out_path("robot_joints.sto"), [&](std::ostream& o) { msk::WriteStorage(o, joints); });
  out.Stage(out_path("wrench.sto"), [&](std::ostream& o) { msk::WriteStorage(o, wrench); });
  out.Stage(out_path("emg.sto"), [&](std::ostream& o) { msk::WriteStorage(o, emg, 9); });
  out.Stage(out_path("grip.sto"), [&](std::ostream& o) { msk::WriteStorage(o, grip_table); });
  out.Stage(out_path("truth_coordinates.mot"), [&](std::ostream& o) { msk::WriteStorage(o, truth_q); });
  out.Stage(out_path("truth_id.sto"), [&](std::ostream& o) { msk::WriteStorage(o, tid); });
  out.Stage(out_path("truth_activation.sto"), [&](std::ostream& o) { msk::WriteStorage(o, tact); });
  trial::StageHandLoad(out, out_path("truth_hand_load_ExternalLoads.xml"), "hand", load_table);
  out.Stage(out_path("trial.json"), [&](std::ostream& o) { trial::WriteTrialManifest(o, man); });
  out.Commit();
  std::ostringstream msg;
  msg << "reach " << 1e3 * s.distance << " mm in " << T << " s; " << nf << " marker frames, " << rk.size() << " robot samples; hand on the handle within "
      << 1e3 * worst_hand << " mm; truth SO unsolved on " << unsolved << " frames; wrote " << out_path("trial.json");
  return msg.str();
}

}  // namespace trial
