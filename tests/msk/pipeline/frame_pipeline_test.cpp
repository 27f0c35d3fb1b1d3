// The streaming pipeline on MoBL-ARMS: markers of a known motion in, and (a) q, q̇, q̈, τ and
// activations close to the truth the motion defines, (b) exactly what the separate stages give
// for the same inputs, (c) the grip muscles held where they were told.

#include "msk/pipeline/frame_pipeline.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "msk/io/coordinate_table.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/model/kinematics.hpp"
#include "support/paths.hpp"

namespace {

// The truth: q(t) = c + A sin(2π f t + φ) on four coordinates, the couplers applied (MoBL-ARMS'
// shoulder and wrist coordinates follow them), and its two derivatives by central differences
// of that (h = 1e-4 s: errors ~1e-7 rad/s², far below what is tested).
struct Wave {
  const char* coordinate;
  double centre, amplitude, f, phase;
};
const Wave kWaves[] = {{"shoulder_elv", 0.9, 0.35, 0.7, 0.3}, {"elv_angle", 0.6, 0.4, 0.5, 0.0}, {"elbow_flexion", 1.0, 0.5, 1.1, 0.9}, {"flexion", 0.0, 0.3, 0.8, 1.8}};

Eigen::VectorXd Pose(const msk::Model& m, double t) {
  Eigen::VectorXd q = m.DefaultCoordinates();
  for (const Wave& w : kWaves) q[m.GetCoordinate(w.coordinate)] = w.centre + w.amplitude * std::sin(2 * M_PI * w.f * t + w.phase);
  msk::ApplyCouplers(m, q);
  return q;
}

void Truth(const msk::Model& m, double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
  const double h = 1e-4;
  q = Pose(m, t);
  const Eigen::VectorXd plus = Pose(m, t + h), minus = Pose(m, t - h);
  qd = (plus - minus) / (2 * h);
  qdd = (plus - 2 * q + minus) / (h * h);
}

msk::FramePipelineOptions Options(const msk::Model& model) {
  msk::FramePipelineOptions o;
  o.frame_period = 0.01;
  o.so.force_model = msk::SoForceModel::kIdeal;
  for (const char* c : {"r_x", "r_y", "r_z", "t_x", "t_y", "t_z"}) o.so.reserves.push_back({model.GetCoordinate(c), 100.0});
  return o;
}

// Every marker of the model, weight 1.
std::vector<msk::IkMarkerTask> AllMarkers(const msk::Model& model) {
  std::vector<msk::IkMarkerTask> tasks;
  for (int k = 0; k < static_cast<int>(model.markers.size()); ++k) tasks.push_back({k, 1.0});
  return tasks;
}

}  // namespace

TEST_CASE("frame pipeline: markers of a known MoBL-ARMS motion give its q, q-dot, q-ddot and torques, and the grip muscles held") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const std::vector<msk::IkMarkerTask> tasks = AllMarkers(model);
  const msk::FramePipelineOptions options = Options(model);
  msk::FramePipeline pipeline(model, tasks, options);
  // The separate stages, run on the same sequence, for the exact comparison.
  msk::MarkerIk ik(model, tasks, {}, options.ik);
  msk::InverseDynamics id(model, options.id);
  msk::StaticOptimizer so(model, options.so);
  Eigen::VectorXd held = Eigen::VectorXd::Constant(pipeline.static_optimizer().num_actuators(), std::nan(""));
  std::vector<int> grip;
  for (const char* m : {"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"}) {
    const auto& names = pipeline.actuator_names();
    const int a = static_cast<int>(std::find(names.begin(), names.end(), m) - names.begin());
    REQUIRE(a < static_cast<int>(names.size()));
    held[a] = m[0] == 'F' ? 0.3 : 0.1;
    grip.push_back(a);
  }
  Eigen::VectorXd q, qd, qdd, q_ik;
  Truth(model, 0, q, qd, qdd);
  pipeline.Reset(q);
  q_ik = q;
  msk::KinematicsWorkspace kin(model);
  Eigen::Matrix3Xd markers(3, model.markers.size());
  std::vector<msk::AppliedLoad> loads(1);
  loads[0].body = model.GetBody("hand");
  loads[0].force = Eigen::Vector3d(0, -10, 5);
  Eigen::VectorXd tau(model.num_coordinates()), tau_truth(model.num_coordinates());
  msk::SoFrameResult r;
  std::vector<Eigen::VectorXd> ik_q;
  double q_err = 0, qd_err = 0, qdd_err = 0, tau_err = 0, tau_range = 0;
  int outputs = 0, exact = 0;
  const int frames = 150;
  for (int f = 0; f < frames; ++f) {
    const double t = 0.01 * f;
    Truth(model, t, q, qd, qdd);
    msk::CalcBodyPoses(model, kin, q);
    msk::CalcMarkerPositions(model, kin, markers);
    ik.Solve(markers, q_ik);
    ik_q.push_back(q_ik);
    const msk::FrameOutput& out = pipeline.Step(t, markers, loads, held);
    if (!out.ready) continue;
    ++outputs;
    const int centre = f - options.lag;
    CHECK(out.time == Approx(0.01 * centre));
    Truth(model, out.time, q, qd, qdd);
    q_err = std::max(q_err, (out.q - q).cwiseAbs().maxCoeff());
    qd_err = std::max(qd_err, (out.qdot - qd).cwiseAbs().maxCoeff());
    qdd_err = std::max(qdd_err, (out.qddot - qdd).cwiseAbs().maxCoeff());
    id.Calc(q, qd, qdd, loads, tau_truth);
    tau_err = std::max(tau_err, (out.tau - tau_truth).cwiseAbs().maxCoeff());
    tau_range = std::max(tau_range, tau_truth.cwiseAbs().maxCoeff());
    // The same stages by hand, on the pipeline's own q and derivatives.
    id.Calc(out.q, out.qdot, out.qddot, loads, tau);
    so.Solve(out.q, out.qdot, tau, held, r);
    exact += out.q == ik_q[static_cast<size_t>(centre)] && out.tau == tau && out.so.activation == r.activation;
    REQUIRE(out.so.converged);
    for (int a : grip) CHECK(out.so.activation[a] == held[a]);
  }
  INFO("q " << q_err << " rad, q-dot " << qd_err << " rad/s, q-ddot " << qdd_err << " rad/s2, tau " << tau_err << " of " << tau_range << " N m");
  CHECK(outputs == frames - 2 * options.lag);
  CHECK(exact == outputs);
  // IK to its tolerances; the derivatives within the window's O(T²) bias on a sinusoid, which
  // for the elbow (ω = 6.9 rad/s, |q-dot| up to 3.5 rad/s) is (ωT)² S4/(6 S2) = 0.27 % of q-dot.
  CHECK(q_err < 1e-4);
  CHECK(qd_err < 0.015);
  CHECK(qdd_err < 0.2);  // |q-ddot| up to 24 rad/s²
  CHECK(tau_err < 0.002 * tau_range);
}

TEST_CASE("frame pipeline: refuses a non-positive frame period and a zero lag") {
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/arm26/arm26.osim"));
  msk::FramePipelineOptions o;
  o.frame_period = 0;
  CHECK_THROWS_WITH(msk::FramePipeline(model, {{0, 1.0}}, o), Catch::Contains("frame period"));
  o.frame_period = 0.01;
  o.lag = 0;
  CHECK_THROWS_WITH(msk::FramePipeline(model, {{0, 1.0}}, o), Catch::Contains("lag"));
}

TEST_CASE("frame pipeline: a grip the arm cannot hold is proven infeasible frame after frame, from the last frame's compromise, as alone") {
  // The synthetic reach (OpenSim 4.6's reference motion) with 20 N down on the hand and the
  // finger flexors and extensors held at 0.05: a run of frames (72–101) no activations balance.
  // Each is solved again by a fresh optimizer; the pipeline's starts from the last frame's
  // compromise (5–13 Newton steps where that settles, against 100–300), carried over the rows
  // both frames match where a torque crossed skip_below between them (8 of the 27 frames: they
  // ran the whole continuation before).
  const msk::Model model = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  const msk::Table motion = msk::ReadStorage(test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot"));
  const Eigen::MatrixXd reach = msk::CoordinatesFromTable(model, motion);
  const std::vector<msk::IkMarkerTask> tasks = AllMarkers(model);
  const msk::FramePipelineOptions options = Options(model);
  msk::FramePipeline pipeline(model, tasks, options);
  const auto& names = pipeline.actuator_names();
  Eigen::VectorXd held = Eigen::VectorXd::Constant(pipeline.static_optimizer().num_actuators(), std::nan(""));
  for (const char* m : {"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"})
    held[std::find(names.begin(), names.end(), m) - names.begin()] = 0.05;
  std::vector<msk::AppliedLoad> loads(1);
  loads[0].body = model.GetBody("hand");
  loads[0].force = Eigen::Vector3d(0, -20, 0);
  msk::KinematicsWorkspace kin(model);
  Eigen::Matrix3Xd markers(3, model.markers.size());
  auto proven = [](const msk::SoFrameResult& f) { return f.message.rfind("infeasible: no activations", 0) == 0; };
  pipeline.Reset(reach.col(0));
  int infeasible = 0, after = 0, settled = 0, run_steps = 0, alone_steps = 0, ipopt = 0;
  double worst = 0;
  bool last_proven = false;
  for (Eigen::Index f = 0; f < reach.cols(); ++f) {
    msk::CalcBodyPoses(model, kin, reach.col(f));
    msk::CalcMarkerPositions(model, kin, markers);
    const msk::FrameOutput& out = pipeline.Step(motion.time[f], markers, loads, held);
    if (!out.ready) continue;
    ipopt += std::string(out.so.solver) == "ipopt";
    const bool now = proven(out.so);
    if (now) {
      ++infeasible;
      msk::StaticOptimizer alone(model, options.so);
      msk::SoFrameResult g;
      alone.Solve(out.q, out.qdot, out.tau, held, g);
      INFO("frame " << f << ": " << out.so.iterations << " steps in the pipeline, " << g.iterations << " alone");
      CHECK(proven(g));
      worst = std::max(worst, (out.so.activation - g.activation).cwiseAbs().maxCoeff());
      if (last_proven) {
        ++after;
        settled += out.so.iterations < 30;
        run_steps += out.so.iterations;
        alone_steps += g.iterations;
      }
    }
    last_proven = now;
  }
  INFO(infeasible << " proven infeasible, " << after << " after another (" << settled << " settled from the last): " << run_steps
                  << " Newton steps, alone " << alone_steps << "; activations within " << worst << "; " << ipopt << " frames to Ipopt");
  CHECK(infeasible >= 20);
  CHECK(ipopt == 0);  // every frame the dense path cannot solve is proven so
  CHECK(settled == after);              // 27 of 27 (19 before the multiplier was carried over changed rows)
  CHECK(run_steps * 10 < alone_steps);  // 273 against 6 313 (1 999 before)
  CHECK(worst < 1e-8);
}
