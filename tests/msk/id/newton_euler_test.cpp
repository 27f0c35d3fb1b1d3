// The Newton–Euler inverse dynamics (a) against Simbody's (calcResidualForceIgnoringConstraints on
// the model's FunctionBased mobilizers, what OpenSim 4.6 computes) at random states with loads on
// every model the suite carries, and (b) in its exact mode against the power balance
// τ·q̇ = dT/dt of the kinetic energy T, which holds for the true dynamics of any model.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "msk/id/inverse_dynamics.hpp"
#include "msk/id/newton_euler.hpp"
#include "simbody_reference/simbody_inverse_dynamics.hpp"
#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"

namespace {

const char* kModels[] = {"models/arm26/arm26.osim", "models/mobl_arms/MOBL_ARMS_41.osim", "tests/reference/opensim-models/gait10dof18musc/subject01.osim",
                         "tests/reference/opensim-models/rajagopal2016/Rajagopal2016.osim"};

// A state inside the coordinates' ranges.
void RandomState(const msk::Model& model, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& u, Eigen::VectorXd& a) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int nq = model.num_coordinates();
  q = model.DefaultCoordinates();
  u.resize(nq);
  a.resize(nq);
  for (int i = 0; i < nq; ++i) {
    const msk::Coordinate& c = model.coordinates[static_cast<size_t>(i)];
    const double lo = std::max(c.range_min, -3.0), hi = std::min(c.range_max, 3.0);
    q[i] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * unit(rng);
    u[i] = 2 * unit(rng);
    a[i] = 10 * unit(rng);
  }
}

// Kinetic energy at (q, q̇) from the bodies' velocities the forward pass computes.
double KineticEnergy(const msk::Model& model, msk::NewtonEulerWorkspace& ws, const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  Eigen::VectorXd tau(q.size());
  msk::CalcNewtonEulerInverseDynamics(model, ws, q, u, Eigen::VectorXd::Zero(q.size()), {}, {}, tau);
  double T = 0;
  for (size_t b = 1; b < model.bodies.size(); ++b) {
    const msk::Body& body = model.bodies[b];
    if (body.mass == 0) continue;
    const msk::Transform& X = ws.kinematics.X_GB[b];
    const Eigen::Vector3d v = ws.v0[b] + ws.omega[b].cross(X.linear() * body.mass_center);
    const Eigen::Matrix3d I = X.linear() * body.inertia * X.linear().transpose();
    T += 0.5 * body.mass * v.squaredNorm() + 0.5 * ws.omega[b].dot(I * ws.omega[b]);
  }
  return T;
}

}  // namespace

TEST_CASE("Newton-Euler inverse dynamics equals Simbody's at random states, loads and limit forces on four models") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const char* file : kModels) {
    INFO(file);
    const msk::Model model = msk::ReadOsim(test::ProjectPath(file));
    const int nq = model.num_coordinates();
    msk::SimbodyInverseDynamics simbody(model);
    msk::NewtonEulerWorkspace ws(model);
    const std::vector<msk::CoordinateLimitForce> limits = msk::CoordinateLimitForcesOf(model);
    double worst = 0;
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q, u, a;
      RandomState(model, rng, q, u, a);
      std::vector<msk::AppliedLoad> loads(2);
      for (auto& l : loads) {
        l.body = 1 + static_cast<int>(rng() % static_cast<unsigned>(model.num_bodies() - 1));
        l.force = 50 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
        l.point = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
        l.torque = 5 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      }
      Eigen::VectorXd expected(nq), tau(nq);
      simbody.Calc(q, u, a, loads, expected);
      msk::CalcNewtonEulerInverseDynamics(model, ws, q, u, a, loads, limits, tau);
      const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
      worst = std::max(worst, (tau - expected).cwiseAbs().maxCoeff() / scale);
      REQUIRE((tau - expected).cwiseAbs().maxCoeff() <= 1e-10 * scale);
    }
    WARN(file << ": largest difference " << worst << " of max |tau|");
  }
}

TEST_CASE("exact Newton-Euler inverse dynamics keeps the power balance, OpenSim's velocity terms break it at coupled rotations") {
  std::mt19937 rng(11);
  for (const char* file : kModels) {
    INFO(file);
    msk::Model model = msk::ReadOsim(test::ProjectPath(file));
    model.gravity.setZero();  // τ·q̇ is then the rate of kinetic energy alone
    const int nq = model.num_coordinates();
    msk::NewtonEulerWorkspace ws(model), ws_T(model);
    msk::NewtonEulerOptions exact;
    exact.exact_coupled_rotations = true;
    double worst_exact = 0, worst_opensim = 0;
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q, u, a, tau(nq), tau_opensim(nq);
      RandomState(model, rng, q, u, a);
      msk::CalcNewtonEulerInverseDynamics(model, ws, q, u, a, {}, {}, tau, exact);
      msk::CalcNewtonEulerInverseDynamics(model, ws, q, u, a, {}, {}, tau_opensim);
      // dT/dt along q(t) = q + u t + a t²/2 by central differences (error O(h²) ~ 1e-9 W).
      const double h = 1e-5;
      const double dT = (KineticEnergy(model, ws_T, q + u * h + 0.5 * a * h * h, u + a * h) -
                         KineticEnergy(model, ws_T, q - u * h + 0.5 * a * h * h, u - a * h)) /
                        (2 * h);
      const double scale = std::max(1.0, std::abs(dT));
      worst_exact = std::max(worst_exact, std::abs(tau.dot(u) - dT) / scale);
      worst_opensim = std::max(worst_opensim, std::abs(tau_opensim.dot(u) - dT) / scale);
    }
    WARN(file << ": relative power imbalance exact " << worst_exact << ", OpenSim's " << worst_opensim);
    CHECK(worst_exact < 1e-7);
    // Only Rajagopal 2016 has joints whose rotations one coordinate drives together (its knees).
    if (std::string(file).find("Rajagopal") != std::string::npos) CHECK(worst_opensim > 1e-6);
    else CHECK(worst_opensim < 1e-7);
  }
}
