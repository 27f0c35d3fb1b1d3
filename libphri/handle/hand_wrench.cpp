#include "phri/handle/hand_wrench.hpp"

namespace phri {
namespace {

// What the handle's own dynamics need, in W: its mass centre, inertia, and the inertial wrench
// (m (a_C − g), I_C α + ω × I_C ω about C).
struct HandleInertialLoad {
  Eigen::Vector3d C, G, S;
  Eigen::Vector3d force, torque_about_C;
};

HandleInertialLoad InertialLoad(const HandleDescription& h, const HandleState& s, const Eigen::Vector3d& g) {
  HandleInertialLoad l;
  const Eigen::Matrix3d& R = s.X_WS.linear();
  l.S = s.X_WS.translation();
  l.C = s.X_WS * h.mass_center;
  l.G = s.X_WS * h.grip_point;
  const FrameMotion mc = ShiftFrameMotion(s.motion, l.C - l.S);
  const Eigen::Matrix3d I_W = R * h.inertia * R.transpose();
  l.force = h.mass * (mc.a - g);
  l.torque_about_C = I_W * mc.alpha + mc.w.cross(I_W * mc.w);
  return l;
}

}  // namespace

HandleState CalcHandleState(const HandleDescription& handle, const Transform& X_WE, const FrameMotion& endpoint) {
  HandleState s;
  s.X_WS = X_WE * handle.X_ES;
  s.motion = ShiftFrameMotion(endpoint, s.X_WS.translation() - X_WE.translation());
  return s;
}

Wrench SensorWrenchInWorld(const HandleState& state, const Vector6d& reading_S) {
  Wrench w;
  w.force = state.X_WS.linear() * reading_S.head<3>();
  w.torque = state.X_WS.linear() * reading_S.tail<3>();
  w.point = state.X_WS.translation();
  return w;
}

Wrench HandWrenchFromSensor(const HandleDescription& handle, const HandleState& state, const Vector6d& reading_S,
                            const Eigen::Vector3d& gravity_W) {
  const HandleInertialLoad l = InertialLoad(handle, state, gravity_W);
  const Wrench sensor = SensorWrenchInWorld(state, reading_S);
  Wrench hand;
  hand.point = l.G;
  hand.force = sensor.force + l.force;  // f_h = f_S + m (a_C − g)
  // τ_h = τ_S + (S − C)×f_S − (G − C)×f_h + I_C α + ω×I_C ω
  hand.torque = sensor.torque + (l.S - l.C).cross(sensor.force) - (l.G - l.C).cross(hand.force) + l.torque_about_C;
  return hand;
}

Vector6d SensorReadingFromHandWrench(const HandleDescription& handle, const HandleState& state, const Wrench& hand,
                                     const Eigen::Vector3d& gravity_W) {
  const HandleInertialLoad l = InertialLoad(handle, state, gravity_W);
  const Wrench h = ShiftWrench(hand, l.G);
  const Eigen::Vector3d f_S = h.force - l.force;
  // τ_S = τ_h + (G − C)×f_h − (S − C)×f_S − (I_C α + ω×I_C ω), the Euler equation solved for τ_S.
  const Eigen::Vector3d t_S = h.torque + (l.G - l.C).cross(h.force) - (l.S - l.C).cross(f_S) - l.torque_about_C;
  Vector6d reading;
  reading.head<3>() = state.X_WS.linear().transpose() * f_S;
  reading.tail<3>() = state.X_WS.linear().transpose() * t_S;
  return reading;
}

Wrench LoadOnHand(const Wrench& w) {
  Wrench out = w;
  out.force = -w.force;
  out.torque = -w.torque;
  return out;
}

}  // namespace phri
