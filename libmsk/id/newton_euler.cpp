#include "msk/id/newton_euler.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace msk {

NewtonEulerWorkspace::NewtonEulerWorkspace(const Model& model)
    : kinematics(model),
      omega(model.bodies.size(), Eigen::Vector3d::Zero()),
      alpha(model.bodies.size(), Eigen::Vector3d::Zero()),
      v0(model.bodies.size(), Eigen::Vector3d::Zero()),
      a0(model.bodies.size(), Eigen::Vector3d::Zero()),
      force(model.bodies.size(), Eigen::Vector3d::Zero()),
      moment(model.bodies.size(), Eigen::Vector3d::Zero()),
      origin_M(model.joints.size(), Eigen::Vector3d::Zero()),
      axis_G(model.joints.size()),
      slope(model.joints.size()),
      mobility(model.joints.size()) {
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    for (size_t k = 0; k < 6; ++k) {
      mobility[j][k] = -1;
      for (size_t c = 0; c < joint.coordinates.size(); ++c)
        if (joint.coordinates[c] == joint.axes[k].coordinate) mobility[j][k] = static_cast<int>(c);
    }
  }
}

namespace {

// One axis' function along the motion: f(q), ḟ = f'(q) q̇, f̈ = f''(q) q̇² + f'(q) q̈, and f'(q).
struct AxisMotion {
  double f = 0, fd = 0, fdd = 0, slope = 0;
};

AxisMotion MotionOf(const TransformAxis& a, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& u,
                    const Eigen::Ref<const Eigen::VectorXd>& udot) {
  AxisMotion m;
  if (a.coordinate < 0) {
    m.f = a.function.Value(0.0);
    return m;
  }
  const double x = q[a.coordinate], v = u[a.coordinate];
  m.f = a.function.Value(x);
  m.slope = a.function.Derivative(x);
  m.fd = m.slope * v;
  m.fdd = a.function.SecondDerivative(x) * v * v + m.slope * udot[a.coordinate];
  return m;
}

}  // namespace

void CalcNewtonEulerInverseDynamics(const Model& model, NewtonEulerWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& u, const Eigen::Ref<const Eigen::VectorXd>& udot,
                                    const std::vector<AppliedLoad>& loads, const std::vector<CoordinateLimitForce>& limits,
                                    Eigen::Ref<Eigen::VectorXd> tau, const NewtonEulerOptions& options) {
  const int nq = model.num_coordinates();
  if (q.size() != nq || u.size() != nq || udot.size() != nq || tau.size() != nq)
    throw std::invalid_argument("inverse dynamics: q, u, udot and tau need " + std::to_string(nq) + " entries");
  if (ws.kinematics.model != &model || ws.omega.size() != model.bodies.size())
    throw std::invalid_argument("inverse dynamics: the workspace was made for another model");
  CalcBodyPoses(model, ws.kinematics, q);
  const std::vector<Transform>& X = ws.kinematics.X_GB;

  // Forward: from ground outwards (joints are ordered parent first).
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    const size_t p = static_cast<size_t>(joint.parent_body), c = static_cast<size_t>(joint.child_body);
    const Transform X_GF = X[p] * joint.X_PF;
    const Eigen::Matrix3d& R_GF = X_GF.linear();
    // The joint's motion of M relative to F, in F: ω = Σ d_k ḟ_k with d_k = R_1⋯R_{k−1} a_k, its
    // rate Σ (d_k f̈_k + (ω_{<k} × d_k) ḟ_k); the translation Σ f_k a_k and its two rates.
    Eigen::Vector3d p_rel = Eigen::Vector3d::Zero(), v_rel = Eigen::Vector3d::Zero(), a_rel = Eigen::Vector3d::Zero();
    Eigen::Vector3d d[3];
    double fd[3], fdd[3];
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    for (int k = 0; k < 3; ++k) {
      const TransformAxis& axis = joint.axes[static_cast<size_t>(k)];
      const AxisMotion m = MotionOf(axis, q, u, udot);
      d[k] = R * axis.axis;
      fd[k] = m.fd;
      fdd[k] = m.fdd;
      ws.axis_G[j][static_cast<size_t>(k)] = R_GF * d[k];
      ws.slope[j][static_cast<size_t>(k)] = m.slope;
      if (m.f != 0.0) R = R * Eigen::AngleAxisd(m.f, axis.axis).toRotationMatrix();  // as CalcJointTransform
    }
    const Eigen::Vector3d w_rel = d[0] * fd[0] + d[1] * fd[1] + d[2] * fd[2];
    // ω_{<1}, ω_{<2}: the angular velocity of the frames after the first and the first two
    // rotations. Simbody's FunctionBased mobilizer (OpenSim 4.6) takes the joint's angular
    // velocity from its first mobility, then from all but its third, for them — the same where
    // mobility k drives rotation k alone, not where one coordinate drives several rotations
    // (Rajagopal 2016's knees; docs/inverse_dynamics.md).
    Eigen::Vector3d w1, w2;
    if (options.exact_coupled_rotations) {
      w1 = d[0] * fd[0];
      w2 = w1 + d[1] * fd[1];
    } else {
      w1 = w2 = Eigen::Vector3d::Zero();
      const int nu = static_cast<int>(joint.coordinates.size());
      for (int k = 0; k < 3; ++k) {
        const int mobility = ws.mobility[j][static_cast<size_t>(k)];
        if (mobility == 0) w1 += d[k] * fd[k];
        if (nu <= 2 || mobility != 2) w2 += d[k] * fd[k];
      }
    }
    const Eigen::Vector3d dw_rel = d[0] * fdd[0] + d[1] * fdd[1] + d[2] * fdd[2] + w1.cross(d[1]) * fd[1] + w2.cross(d[2]) * fd[2];
    for (int k = 3; k < 6; ++k) {
      const TransformAxis& axis = joint.axes[static_cast<size_t>(k)];
      const AxisMotion m = MotionOf(axis, q, u, udot);
      p_rel += m.f * axis.axis;
      v_rel += m.fd * axis.axis;
      a_rel += m.fdd * axis.axis;
      ws.axis_G[j][static_cast<size_t>(k)] = R_GF * axis.axis;
      ws.slope[j][static_cast<size_t>(k)] = m.slope;
    }
    // Into ground. The child turns with its parent plus the joint: α_c = α_p + R dω + ω_p × R ω.
    const Eigen::Vector3d w_G = R_GF * w_rel, v_G = R_GF * v_rel;
    ws.omega[c] = ws.omega[p] + w_G;
    ws.alpha[c] = ws.alpha[p] + R_GF * dw_rel + ws.omega[p].cross(w_G);
    // M's origin moves in the parent: the parent's point there, the relative motion, Coriolis.
    const Eigen::Vector3d o_M = X_GF * p_rel, r_p = o_M - X[p].translation();
    const Eigen::Vector3d v_M = ws.v0[p] + ws.omega[p].cross(r_p) + v_G;
    const Eigen::Vector3d a_M = ws.a0[p] + ws.alpha[p].cross(r_p) + ws.omega[p].cross(ws.omega[p].cross(r_p)) + R_GF * a_rel +
                                2.0 * ws.omega[p].cross(v_G);
    ws.origin_M[j] = o_M;
    // The child's origin is fixed in M.
    const Eigen::Vector3d r_c = X[c].translation() - o_M;
    ws.v0[c] = v_M + ws.omega[c].cross(r_c);
    ws.a0[c] = a_M + ws.alpha[c].cross(r_c) + ws.omega[c].cross(ws.omega[c].cross(r_c));
  }

  // Each body's inertial minus applied wrench: force, and moment about the ground origin.
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    ws.force[b].setZero();
    ws.moment[b].setZero();
    const Body& body = model.bodies[b];
    if (b == 0 || body.mass == 0) continue;  // a massless body carries no inertia (as in simbody_system.cpp)
    const Eigen::Matrix3d& R_GB = X[b].linear();
    const Eigen::Vector3d x = X[b] * body.mass_center, r = x - X[b].translation();
    const Eigen::Vector3d a = ws.a0[b] + ws.alpha[b].cross(r) + ws.omega[b].cross(ws.omega[b].cross(r));
    const Eigen::Matrix3d I = R_GB * body.inertia * R_GB.transpose();
    const Eigen::Vector3d f = body.mass * (a - model.gravity);
    ws.force[b] = f;
    ws.moment[b] = x.cross(f) + I * ws.alpha[b] + ws.omega[b].cross(I * ws.omega[b]);
  }
  for (const AppliedLoad& l : loads) {
    const size_t b = static_cast<size_t>(l.body);
    ws.force[b] -= l.force;
    ws.moment[b] -= l.point.cross(l.force) + l.torque;
  }

  // Backward: each subtree's wrench, about the joint's M origin, on the joint's partial velocities.
  tau.setZero();
  for (size_t j = model.joints.size(); j-- > 0;) {
    const Joint& joint = model.joints[j];
    const size_t p = static_cast<size_t>(joint.parent_body), c = static_cast<size_t>(joint.child_body);
    const Eigen::Vector3d N = ws.moment[c] - ws.origin_M[j].cross(ws.force[c]);
    for (int k = 0; k < 6; ++k) {
      const int i = joint.axes[static_cast<size_t>(k)].coordinate;
      if (i < 0) continue;
      const Eigen::Vector3d& e = ws.axis_G[j][static_cast<size_t>(k)];
      tau[i] += ws.slope[j][static_cast<size_t>(k)] * (k < 3 ? e.dot(N) : e.dot(ws.force[c]));
    }
    ws.force[p] += ws.force[c];
    ws.moment[p] += ws.moment[c];
  }
  for (const CoordinateLimitForce& f : limits) tau[f.coordinate] -= f.Force(q[f.coordinate], u[f.coordinate]);
}

}  // namespace msk
