// Static optimisation against OpenSim 4.6 (arm26 and MoBL-ARMS, OpenSim's objective) and by
// its own definition in the thesis' torque formulation: torque balance, the closed form where
// no bound is active, held activations, reserves.

#include "msk/so/static_optimization.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <sstream>
#include <thread>

#include "msk/id/coordinate_smoothing.hpp"
#include "msk/id/inverse_dynamics.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

struct Trial {
  msk::Model model;
  msk::Table motion;
  msk::SmoothedCoordinates s;
  msk::ExternalLoadSet loads;
};

Trial Load(const std::string& model, const std::string& motion, double cutoff, const std::string& loads, msk::AccelerationSource source) {
  Trial t{msk::ReadOsim(model), msk::ReadStorage(motion), {}, {}};
  const Eigen::MatrixXd Q = msk::CoordinatesFromTable(t.model, t.motion);
  t.s = msk::SmoothCoordinates(t.motion.time, Q.transpose(), cutoff, source);
  if (!loads.empty()) {
    const msk::ExternalLoads spec = msk::ReadExternalLoads(loads);
    const std::string data = msk::ResolveExternalLoadsData(loads, spec);
    t.loads = msk::ExternalLoadSet(t.model, spec, msk::ReadStorage(data), data);
  }
  return t;
}

// MoBL-ARMS with the thorax welded, the synthetic motion and its hand load (OpenSim 4.6's inputs).
Trial MoblWithHandLoad(msk::AccelerationSource source) {
  const std::string ref = "reference/opensim-4.6/mobl/";
  return Load(test::ReferencePath(ref + "inputs/mobl41_thoraxwelded.osim"), test::ReferencePath(ref + "synthetic_motion.mot"), -1,
              test::ReferencePath(ref + "inputs/hand_load_ExternalLoads.xml"), source);
}

// OpenSim's objective with the force-length-velocity optimal force (use_muscle_physiology).
msk::StaticOptimizationOptions OpenSimPhysiological() {
  msk::StaticOptimizationOptions o;
  o.objective = msk::SoObjective::kOpenSim;
  o.force_model = msk::SoForceModel::kForceLengthVelocity;
  return o;
}

struct Run {
  Eigen::MatrixXd activation, force;  // frames x actuators
  std::vector<msk::SoFrameResult> frames;
  std::vector<Eigen::MatrixXd> G;  // generalized force per activation, per frame
  std::vector<Eigen::VectorXd> tau, g0;
  std::vector<std::string> names;
};

Run Solve(const Trial& t, const msk::StaticOptimizationOptions& o, const Eigen::VectorXd& fixed = {}, int max_frames = -1) {
  msk::StaticOptimizer so(t.model, o);
  msk::InverseDynamics id(t.model);
  Run r;
  r.names = so.actuator_names();
  const int n = max_frames < 0 ? t.motion.num_frames() : std::min(max_frames, t.motion.num_frames());
  r.activation.resize(n, so.num_actuators());
  r.force.resize(n, so.num_actuators());
  std::vector<msk::AppliedLoad> applied;
  Eigen::VectorXd tau(t.model.num_coordinates());
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = t.s.q.row(k).transpose(), u = t.s.u.row(k).transpose(), a = t.s.udot.row(k).transpose();
    id.UpdateKinematics(q);
    if (!t.loads.empty()) t.loads.At(t.motion.time[k], id.kinematics(), applied);
    id.Calc(q, u, a, applied, tau);
    msk::SoFrameResult f;
    so.Solve(q, u, tau, fixed, f);
    r.activation.row(k) = f.activation.transpose();
    r.force.row(k) = f.force.transpose();
    r.frames.push_back(f);
    r.G.push_back(so.generalized_force_per_activation());
    r.tau.push_back(so.projected_torque());
    r.g0.push_back(so.passive_generalized_force());
  }
  return r;
}

// Largest |ours − OpenSim| per muscle over all frames.
std::map<std::string, double> WorstPerMuscle(const Run& r, const Eigen::MatrixXd& ours, const msk::Table& ref, int& frames_out) {
  std::map<std::string, double> worst;
  REQUIRE(ref.num_frames() == ours.rows());
  frames_out = ref.num_frames();
  for (size_t i = 0; i < r.names.size(); ++i) {
    const int c = ref.FindColumn(r.names[i]);
    REQUIRE(c >= 0);
    worst[r.names[i]] = (ours.col(static_cast<Eigen::Index>(i)) - ref.values.col(c)).cwiseAbs().maxCoeff();
  }
  return worst;
}

const char* kArm26Ik = "data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot";

}  // namespace

TEST_CASE("so: arm26 with OpenSim's objective matches OpenSim 4.6 StaticOptimization (physiological and not)") {
  const Trial t = Load(test::ProjectPath("models/arm26/arm26.osim"), test::ReferencePath(kArm26Ik), 6.0, "", msk::AccelerationSource::kSpeedSpline);
  for (const bool physiology : {true, false}) {
    msk::StaticOptimizationOptions o;
    o.objective = msk::SoObjective::kOpenSim;
    o.force_model = physiology ? msk::SoForceModel::kForceLengthVelocity : msk::SoForceModel::kIdeal;
    const Run r = Solve(t, o);
    const std::string dir = std::string("reference/opensim-4.6/arm26/") + (physiology ? "SO_physiological/" : "SO_nonphysiological/");
    const msk::Table act = msk::ReadStorage(test::ReferencePath(dir + "arm26_StaticOptimization_activation.sto"));
    const msk::Table frc = msk::ReadStorage(test::ReferencePath(dir + "arm26_StaticOptimization_force.sto"));
    int n = 0;
    const auto wa = WorstPerMuscle(r, r.activation, act, n);
    const auto wf = WorstPerMuscle(r, r.force, frc, n);
    std::ostringstream s;
    for (const auto& [name, e] : wa) s << name << ": activation " << e << ", force " << wf.at(name) << " N\n";
    WARN((physiology ? "physiological" : "non-physiological") << ", worst over " << n << " frames:\n" << s.str());
    for (const auto& f : r.frames) CHECK(f.converged);
    for (const auto& [name, e] : wa) {
      INFO(name);
      CHECK(e <= 0.01);  // issue 7's tolerance
    }
    // Issue 7 asks for 2 N. OpenSim stops its interior-point solver at the setup's convergence
    // criterion, 1e-4, which leaves its forces up to 2.45 N (BRA) from the optimum; 3 N guards
    // today's agreement with that unconverged answer (worst 2.18 N / 2.45 N, all of it BRA and
    // BICshort). The same problem run by OpenSim 4.6 to 1e-10
    // (tests/fixtures/opensim_so_tight, scripts/make_so_tight_fixture.py) is what we solve:
    // forces within 0.01 N, activations within 1e-5 at every frame (today 0.0003 N).
    for (const auto& [name, e] : wf) {
      INFO(name);
      CHECK(e <= 3.0);
    }
    const std::string tight = std::string("tests/fixtures/opensim_so_tight/") + (physiology ? "physiological_" : "nonphysiological_");
    const msk::Table tight_act = msk::ReadStorage(test::ProjectPath(tight + "activation.sto"));
    const msk::Table tight_frc = msk::ReadStorage(test::ProjectPath(tight + "force.sto"));
    const auto ta = WorstPerMuscle(r, r.activation, tight_act, n);
    const auto tf = WorstPerMuscle(r, r.force, tight_frc, n);
    for (const auto& [name, e] : ta) {
      INFO(name << " against OpenSim converged to 1e-10: activation " << e << ", force " << tf.at(name) << " N");
      CHECK(e <= 1e-5);
      CHECK(tf.at(name) <= 0.01);
    }
  }
}

TEST_CASE("so: MoBL-ARMS with OpenSim's objective against OpenSim 4.6 (thorax welded, hand load)") {
  const std::string ref = "reference/opensim-4.6/mobl/";
  const Trial t = MoblWithHandLoad(msk::AccelerationSource::kSpeedSpline);
  msk::StaticOptimizationOptions o = OpenSimPhysiological();
  const Run r = Solve(t, o);
  const msk::Table act = msk::ReadStorage(test::ReferencePath(ref + "SO_phys/mobl_StaticOptimization_activation.sto"));
  int frames = 0;
  const auto worst = WorstPerMuscle(r, r.activation, act, frames);
  int within = 0, total = 0;
  std::ostringstream s;
  for (size_t i = 0; i < r.names.size(); ++i) {
    const int c = act.FindColumn(r.names[i]);
    int ok = 0;
    for (int k = 0; k < frames; ++k) ok += std::abs(r.activation(k, static_cast<Eigen::Index>(i)) - act.values(k, c)) <= 0.02;
    within += ok;
    total += frames;
    s << r.names[i] << ": " << ok << "/" << frames << " frames within 0.02, worst " << worst.at(r.names[i]) << "\n";
  }
  // The same with −dL/dq instead of the moment arms OpenSim applies: how far our consistent
  // moment arms move each muscle from OpenSim's answer.
  o.opensim_moment_arms = false;
  const Run consistent = Solve(t, o);
  int within_consistent = 0;
  std::ostringstream shift;
  for (size_t i = 0; i < r.names.size(); ++i) {
    const int c = act.FindColumn(r.names[i]);
    double moved = 0;
    for (int k = 0; k < frames; ++k) {
      within_consistent += std::abs(consistent.activation(k, static_cast<Eigen::Index>(i)) - act.values(k, c)) <= 0.02;
      moved = test::Worst(moved, std::abs(consistent.activation(k, static_cast<Eigen::Index>(i)) - r.activation(k, static_cast<Eigen::Index>(i))));
    }
    if (moved > 0.01) shift << r.names[i] << " " << moved << "; ";
  }
  WARN("MoBL-ARMS activations vs OpenSim, per muscle:\n" << s.str() << "all: " << within << "/" << total << "\nwith -dL/dq instead: " << within_consistent
                                                          << "/" << total << "; muscles moved by more than 0.01 (max over frames): " << shift.str());
  for (const auto& f : r.frames) {
    CHECK(f.converged);
    CHECK(f.residual < 1e-6);
  }
  // Issue 7: within 0.02 of OpenSim's at every frame. It takes OpenSim's applied moment arms
  // (contacts frozen, docs/moment_arms.md), its lengthening speeds, and its optimal force for
  // Millard muscles, which is not projected onto the tendon (force_law.hpp). With −dL/dq
  // instead, 96.7 % of (frame, muscle) samples; the shoulder muscles move most.
  CHECK(within == total);
  CHECK(within > within_consistent);
}

TEST_CASE("so: torque objective on MoBL-ARMS balances the torques and equals the closed form where no bound is active") {
  const Trial t = Load(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"), test::ReferencePath("reference/opensim-4.6/mobl/synthetic_motion.mot"),
                       -1, test::ReferencePath("reference/opensim-4.6/mobl/inputs/hand_load_ExternalLoads.xml"),
                       msk::AccelerationSource::kCoordinateSpline);
  msk::StaticOptimizationOptions o;
  o.objective = msk::SoObjective::kTorque;
  o.force_model = msk::SoForceModel::kIdeal;
  o.skip_below = 0.1;
  // The free thorax (6 coordinates) carries generalized forces no muscle balances; reserves there.
  for (const char* c : {"r_x", "r_y", "r_z", "t_x", "t_y", "t_z"}) o.reserves.push_back({t.model.GetCoordinate(c), 100.0});
  const Run r = Solve(t, o);
  int interior = 0, solved = 0;
  double worst_residual = 0, worst_closed = 0, worst_kkt = -1;
  for (size_t k = 0; k < r.frames.size(); ++k) {
    const msk::SoFrameResult& f = r.frames[k];
    if (!f.converged) continue;
    ++solved;
    worst_residual = test::Worst(worst_residual, f.residual);
    // Closed form on the matched rows for the activations off their bounds, the others held:
    // a_F = G_Fᵀ λ with λ = (G_F G_Fᵀ)⁻¹ (τ − G_B a_B); and the multipliers certify the
    // optimum: (Gᵀλ)_i ≤ a_i at a lower bound, ≥ a_i at an upper one.
    const Eigen::VectorXd& a = f.activation;
    std::vector<int> rows;
    for (Eigen::Index j = 0; j < r.tau[k].size(); ++j)
      if (std::abs(r.tau[k][j]) >= o.skip_below) rows.push_back(static_cast<int>(j));
    const Eigen::Index m = static_cast<Eigen::Index>(rows.size()), n = a.size();
    Eigen::MatrixXd G(m, n), GF(m, n);
    Eigen::VectorXd b(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      G.row(i) = r.G[k].row(rows[static_cast<size_t>(i)]);
      b[i] = r.tau[k][rows[static_cast<size_t>(i)]];
    }
    GF = G;
    std::vector<char> bounded(static_cast<size_t>(n), 0);
    for (Eigen::Index i = 0; i < 50; ++i)
      if (a[i] <= 1e-9 || a[i] >= 1 - 1e-9) {
        bounded[static_cast<size_t>(i)] = 1;
        GF.col(i).setZero();
        b -= G.col(i) * a[i];
      }
    const Eigen::VectorXd lambda = (GF * GF.transpose()).ldlt().solve(b);
    const Eigen::VectorXd g = G.transpose() * lambda;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!bounded[static_cast<size_t>(i)]) {
        worst_closed = test::Worst(worst_closed, std::abs(g[i] - a[i]));
        ++interior;
      } else {
        worst_kkt = test::Worst(worst_kkt, a[i] <= 1e-9 ? g[i] - a[i] : a[i] - g[i]);  // must be <= 0
      }
    }
  }
  WARN(solved << "/" << r.frames.size() << " frames solved, " << interior << " activations off their bounds; worst residual " << worst_residual
              << " N m, worst |a - closed form| " << worst_closed << ", worst bound multiplier sign violation " << worst_kkt);
  CHECK(solved == static_cast<int>(r.frames.size()));
  CHECK(worst_residual <= 1e-6);
  CHECK(interior > 1000);
  CHECK(worst_closed < 1e-9);
  CHECK(worst_kkt < 1e-9);
}

TEST_CASE("so: held activations stay as given and the other muscles still balance the torques") {
  const Trial t = MoblWithHandLoad(msk::AccelerationSource::kCoordinateSpline);
  msk::StaticOptimizationOptions o;
  // Ideal muscles: with force-length-velocity, 32 frames of this motion are infeasible in the
  // torque objective because our ECRL and EDCM torus paths stretch to 0.85-0.91 m there and
  // their passive force exceeds what the wrist muscles can hold (see the issue 7 note).
  o.force_model = msk::SoForceModel::kIdeal;
  const Run free = Solve(t, o);
  for (const auto& f : free.frames) REQUIRE(f.converged);
  msk::StaticOptimizer probe(t.model, o);
  Eigen::VectorXd fixed = Eigen::VectorXd::Constant(probe.num_actuators(), std::nan(""));
  std::vector<int> held;
  for (const char* m : {"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"}) {
    for (int i = 0; i < probe.num_actuators(); ++i)
      if (probe.actuator_names()[static_cast<size_t>(i)] == m) held.push_back(i);
  }
  REQUIRE(held.size() == 8);
  for (int i : held) fixed[i] = 0.2;  // a light grip
  const Run r = Solve(t, o, fixed);
  double moved = 0;
  for (size_t k = 0; k < r.frames.size(); ++k) {
    INFO("frame " << k << ": " << r.frames[k].message << ", residual " << r.frames[k].residual);
    REQUIRE(r.frames[k].converged);
    CHECK(r.frames[k].residual <= 1e-6);
    for (int i : held) CHECK(r.activation(static_cast<Eigen::Index>(k), i) == 0.2);
    moved = test::Worst(moved, (r.activation.row(static_cast<Eigen::Index>(k)) - free.activation.row(static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff());
  }
  CHECK(moved > 0.05);  // holding the forearm muscles does redistribute the others
}

TEST_CASE("so: a frame beyond the muscles' strength is reported, and reserve actuators make it solvable") {
  const Trial t = Load(test::ProjectPath("models/arm26/arm26.osim"), test::ReferencePath(kArm26Ik), 6.0, "", msk::AccelerationSource::kCoordinateSpline);
  msk::StaticOptimizationOptions o;
  o.force_model = msk::SoForceModel::kIdeal;
  msk::StaticOptimizer so(t.model, o);
  const int k = 60;
  const Eigen::VectorXd q = t.s.q.row(k).transpose(), u = t.s.u.row(k).transpose();
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(t.model.num_coordinates());
  tau[t.model.GetCoordinate("r_elbow_flex")] = 500;  // far beyond the flexors (≈ 30 N m at full activation)
  msk::SoFrameResult f;
  so.Solve(q, u, tau, {}, f);
  CHECK_FALSE(f.converged);
  CHECK_FALSE(f.message.empty());
  CHECK(f.residual > 100);
  // Proven infeasible by the dense path, so Ipopt is not run: the frame gets the bounded
  // least-squares compromise, here every elbow flexor at full activation.
  CHECK(std::string(f.solver) == "dense");
  CHECK_THAT(f.message, Catch::StartsWith("infeasible"));
  const std::vector<std::string>& names = so.actuator_names();
  for (const char* m : {"BIClong", "BICshort", "BRA"}) {
    const auto it = std::find(names.begin(), names.end(), m);
    REQUIRE(it != names.end());
    CHECK(f.activation[it - names.begin()] == 1.0);
  }
  o.reserves.push_back({t.model.GetCoordinate("r_elbow_flex"), 100.0});
  msk::StaticOptimizer with_reserve(t.model, o);
  with_reserve.Solve(q, u, tau, {}, f);
  REQUIRE(f.converged);
  CHECK(f.residual < 1e-6);
  CHECK(f.reserve_torque > 400);  // the reserve carries what the muscles cannot
  CHECK(with_reserve.actuator_names().back() == "r_elbow_flex_reserve");
}

TEST_CASE("so: one SoProblem shared by two threads, each with its own workspace, solves exactly as one StaticOptimizer alone") {
  const Trial t = MoblWithHandLoad(msk::AccelerationSource::kSpeedSpline);
  msk::StaticOptimizationOptions o = OpenSimPhysiological();
  // Exponent 2 takes the dense path; exponent 3 sends every frame through Ipopt, whose MUMPS the
  // two threads must take turns with (interior_point.cpp).
  SECTION("dense") { o.exponent = 2; }
  SECTION("ipopt") { o.exponent = 3; }
  const int frames = std::min(o.exponent == 2 ? 30 : 8, t.motion.num_frames());
  const Run alone = Solve(t, o, {}, frames);
  for (const msk::SoFrameResult& f : alone.frames) REQUIRE(f.solver == std::string(o.exponent == 2 ? "dense" : "ipopt"));
  // The inverse dynamics of each frame, once, for both threads.
  msk::InverseDynamics id(t.model);
  std::vector<Eigen::VectorXd> tau(static_cast<size_t>(frames), Eigen::VectorXd(t.model.num_coordinates()));
  std::vector<msk::AppliedLoad> applied;
  for (int k = 0; k < frames; ++k) {
    const Eigen::VectorXd q = t.s.q.row(k).transpose();
    id.UpdateKinematics(q);
    t.loads.At(t.motion.time[k], id.kinematics(), applied);
    id.Calc(q, t.s.u.row(k).transpose(), t.s.udot.row(k).transpose(), applied, tau[static_cast<size_t>(k)]);
  }
  const msk::SoProblem problem(t.model, o);
  Eigen::MatrixXd by_thread[2];
  std::thread threads[2];
  for (int n = 0; n < 2; ++n)
    threads[n] = std::thread([&, n] {
      msk::SoWorkspace ws(problem);
      Eigen::MatrixXd A(frames, problem.num_actuators());
      msk::SoFrameResult f;
      for (int k = 0; k < frames; ++k) {
        msk::SolveSo(problem, ws, t.s.q.row(k).transpose(), t.s.u.row(k).transpose(), tau[static_cast<size_t>(k)], {}, f);
        A.row(k) = f.activation.transpose();
      }
      by_thread[n] = A;
    });
  for (std::thread& th : threads) th.join();
  const Eigen::MatrixXd& expected = alone.activation;
  CHECK((by_thread[0].array() == expected.array()).all());  // bit for bit
  CHECK((by_thread[1].array() == expected.array()).all());

  // A workspace is sized for its problem; another problem's is refused, not overrun.
  msk::StaticOptimizationOptions reserves = o;
  reserves.reserves.push_back({t.model.FindCoordinate("elbow_flexion"), 10.0});
  const msk::SoProblem other(t.model, reserves);
  msk::SoWorkspace wrong(other);
  msk::SoFrameResult f;
  CHECK_THROWS_AS(msk::SolveSo(problem, wrong, t.s.q.row(0).transpose(), t.s.u.row(0).transpose(), tau[0], {}, f), std::invalid_argument);
}

TEST_CASE("so: the last frame's lengths are the model's reported ones, with either force model") {
  // With the ideal force model SolveSo does not evaluate the reported lengths (only the force
  // path's, with the moment arms); lengths() evaluates them on asking. Both must be what
  // CalcPathLengths reports, which differs from the force path's on MoBL-ARMS's multi-wrap paths.
  const Trial t = MoblWithHandLoad(msk::AccelerationSource::kCoordinateSpline);
  const Eigen::MatrixXd Q = msk::CoordinatesFromTable(t.model, t.motion);
  const int nq = t.model.num_coordinates();
  double force_path_apart = 0;
  for (const msk::SoForceModel model : {msk::SoForceModel::kIdeal, msk::SoForceModel::kForceLengthVelocity}) {
    msk::StaticOptimizationOptions o;
    o.force_model = model;
    msk::StaticOptimizer so(t.model, o);
    std::vector<const msk::PathDescription*> paths;
    for (int m : so.muscles()) paths.push_back(&t.model.muscles[static_cast<size_t>(m)].path);
    msk::PathWorkspace reported(t.model), force(t.model, msk::ForcePathConvention(t.model.path_convention));
    Eigen::VectorXd L(static_cast<Eigen::Index>(paths.size())), Lf(L.size());
    msk::SoFrameResult out;
    for (Eigen::Index f = 0; f < Q.cols(); f += 20) {
      so.Solve(Q.col(f), Eigen::VectorXd::Zero(nq), Eigen::VectorXd::Zero(nq), {}, out);
      msk::CalcPathLengths(t.model, paths, Q.col(f), reported, L);
      msk::CalcPathLengths(t.model, paths, Q.col(f), force, Lf);
      CHECK((so.lengths() - L).cwiseAbs().maxCoeff() == 0.0);
      force_path_apart = std::max(force_path_apart, (Lf - L).cwiseAbs().maxCoeff());
    }
  }
  WARN("the force path's lengths differ from the reported ones by up to " << force_path_apart << " m");
  CHECK(force_path_apart > 1e-6);  // otherwise this test could not tell them apart
}

TEST_CASE("so: frames far beyond the muscles' strength are proven infeasible in a few hundred steps, in a run as alone") {
  // MoBL-ARMS with the torque objective under five times the hand load: runs of frames no
  // activations can balance, by far. A run tries each frame after a proven one by its proof
  // first; a fresh optimizer per frame tries the ascent (which fails) first. Their compromises
  // stall at round-off (λ = r/ε beyond 1e7), where every stage used to run to its 100 steps:
  // 487 steps a frame alone before, 233 now; 140 in the run.
  const double kLoad = 5;
  const Trial t = MoblWithHandLoad(msk::AccelerationSource::kCoordinateSpline);
  msk::StaticOptimizationOptions o;
  o.objective = msk::SoObjective::kTorque;
  msk::StaticOptimizer run(t.model, o);
  msk::InverseDynamics id(t.model);
  std::vector<msk::AppliedLoad> applied;
  Eigen::VectorXd tau(t.model.num_coordinates());
  auto proven = [](const msk::SoFrameResult& f) { return f.message.rfind("infeasible: no activations", 0) == 0; };
  int infeasible = 0, after_infeasible = 0, run_steps = 0, alone_steps = 0;
  double worst = 0;
  bool last_proven = false;
  for (int k = 0; k < t.motion.num_frames(); ++k) {
    const Eigen::VectorXd q = t.s.q.row(k).transpose(), u = t.s.u.row(k).transpose(), a = t.s.udot.row(k).transpose();
    id.UpdateKinematics(q);
    t.loads.At(t.motion.time[static_cast<size_t>(k)], id.kinematics(), applied);
    for (msk::AppliedLoad& l : applied) l.force *= kLoad, l.torque *= kLoad;
    id.Calc(q, u, a, applied, tau);
    msk::SoFrameResult f;
    run.Solve(q, u, tau, {}, f);
    const bool now = proven(f);
    if (now) {
      ++infeasible;
      msk::StaticOptimizer alone(t.model, o);
      msk::SoFrameResult g;
      alone.Solve(q, u, tau, {}, g);
      INFO("frame " << k << ": " << f.iterations << " steps in the run, " << g.iterations << " alone");
      CHECK(proven(g));
      worst = std::max(worst, (f.activation - g.activation).cwiseAbs().maxCoeff());
      if (last_proven) {
        ++after_infeasible;
        run_steps += f.iterations;
        alone_steps += g.iterations;
      }
    }
    last_proven = now;
  }
  INFO(infeasible << " frames proven infeasible, " << after_infeasible << " after another: " << run_steps << " Newton steps in the run, "
                  << alone_steps << " alone; activations differ by up to " << worst);
  CHECK(infeasible >= 50);
  CHECK(worst < 1e-7);
  CHECK(run_steps + 50 * after_infeasible < alone_steps);  // the failing ascent spared (91 steps a frame)
  CHECK(alone_steps < 300 * after_infeasible);
}
