// The serial robot for Python: FK, the endpoint Jacobian, damped least squares, RNEA.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "phri/control/admittance.hpp"
#include "phri/handle/hand_load_trajectory.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"
#include "phri/robot/robot_model.hpp"
#include "phri_bindings.hpp"

namespace bindings {
namespace {

// The robot with the workspace its calls use: Python objects are used from one thread at a time
// (the GIL), so one workspace per robot object is enough.
struct Robot {
  explicit Robot(phri::RobotModel m) : model(std::move(m)), ws(model) {}
  Robot(const Robot&) = delete;  // ws points at model
  Robot& operator=(const Robot&) = delete;
  phri::RobotModel model;
  phri::RobotWorkspace ws;
  void Check(const Eigen::VectorXd& q, const char* what) const {
    if (q.size() != model.num_joints())
      throw std::invalid_argument(std::string(what) + " has " + std::to_string(q.size()) + " entries; the robot has " +
                                  std::to_string(model.num_joints()) + " joints");
  }
};

Eigen::Matrix4d EndpointPose(Robot& r, const Eigen::VectorXd& q) {
  r.Check(q, "q");
  phri::CalcRobotKinematics(r.model, r.ws, q);
  return r.ws.X_WE.matrix();
}

Eigen::Matrix<double, 6, Eigen::Dynamic> Jacobian(Robot& r, const Eigen::VectorXd& q) {
  r.Check(q, "q");
  phri::CalcRobotKinematics(r.model, r.ws, q);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, r.model.num_joints());
  phri::CalcEndpointJacobian(r.model, r.ws, J);
  return J;
}

}  // namespace

void BindRobot(py::module_& m) {
  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot", "A serial arm from a URDF, base link to tip link.")
      .def_static(
          "load", [](const std::string& path, const std::string& base, const std::string& tip) { return std::make_shared<Robot>(phri::ReadUrdf(path, base, tip)); },
          py::arg("path"), py::arg("base_link") = "base", py::arg("tip_link") = "right_hand", "Reads the chain from a URDF file.")
      .def_property_readonly("name", [](const Robot& r) { return r.model.name; })
      .def_property_readonly("num_joints", [](const Robot& r) { return r.model.num_joints(); })
      .def_property_readonly("joint_names",
                             [](const Robot& r) {
                               std::vector<std::string> n;
                               for (const auto& j : r.model.joints) n.push_back(j.name);
                               return n;
                             })
      .def_property_readonly("joint_limits",
                             [](const Robot& r) {
                               Eigen::MatrixXd l(r.model.num_joints(), 2);
                               for (int i = 0; i < r.model.num_joints(); ++i) l.row(i) << r.model.joints[static_cast<size_t>(i)].lower, r.model.joints[static_cast<size_t>(i)].upper;
                               return l;
                             },
                             "joints × (lower, upper), rad or m")
      .def("endpoint_pose", &EndpointPose, py::arg("q"), "The tip frame in the world: a 4 × 4 homogeneous transform.")
      .def("jacobian", &Jacobian, py::arg("q"), "The tip origin's geometric Jacobian, world-aligned: 6 × joints, linear velocity rows first, then angular.")
      .def(
          "inverse_dynamics",
          [](Robot& r, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
            r.Check(q, "q");
            r.Check(v, "v");
            r.Check(a, "a");
            return Eigen::VectorXd(phri::CalcInverseDynamics(r.model, r.ws, q, v, a));
          },
          py::arg("q"), py::arg("v"), py::arg("a"), "Joint torques by recursive Newton–Euler, gravity included.");
  m.def(
      "hand_load",
      [](Robot& r, const std::string& handle, const Eigen::VectorXd& robot_time, const Eigen::MatrixXd& joints, const Eigen::VectorXd& wrench_time,
         const Eigen::MatrixXd& readings, bool segment) {
        const phri::HandleDescription h = phri::ReadHandle(handle);
        phri::HandLoadOptions o;
        o.segment = segment;
        const phri::HandLoadTrajectory t = phri::CalcHandLoadTrajectory(r.model, h, robot_time, Shaped(joints, robot_time.size(), r.model.num_joints(), "joints"),
                                                                      wrench_time, Shaped(readings, wrench_time.size(), 6, "readings"), o);
        return py::dict(py::arg("time") = t.time, py::arg("force") = t.force, py::arg("point") = t.point, py::arg("torque") = t.torque,
                        py::arg("endpoint") = t.endpoint, py::arg("endpoint_speed") = t.endpoint_speed, py::arg("first_sample") = t.first_sample);
      },
      py::arg("robot"), py::arg("handle"), py::arg("robot_time"), py::arg("joints"), py::arg("wrench_time"), py::arg("readings"), py::arg("segment") = false,
      "phri-robot hand-load: the load on the hand (force, point of application, torque about it; world frame) at each robot sample, "
      "from the robot's joints (samples × joints) and the F/T readings (samples × 6, sensor frame) on their own clock, through the "
      "handle's dynamics (a handle .json). segment: keep only the movement (2.5 cm/s rule).");
  m.def(
      "simulate_admittance",
      [](Robot& r, const Eigen::VectorXd& q0, const Eigen::MatrixXd& wrenches, const std::optional<Eigen::VectorXd>& gain, double damping, double dt,
         double velocity_fraction) {
        r.Check(q0, "q0");
        phri::AdmittanceParameters p;
        if (gain) p.gain = Sized(*gain, 6, "gain").asDiagonal();
        p.lambda = damping;
        p.dt = dt;
        p.velocity_fraction = velocity_fraction;
        return phri::SimulateAdmittance(r.model, p, q0, Shaped(wrenches, -1, 6, "wrenches"));
      },
      py::arg("robot"), py::arg("q0"), py::arg("wrenches"), py::arg("gain") = py::none(), py::arg("damping") = 0.1, py::arg("dt") = 0.01,
      py::arg("velocity_fraction") = 1.0,
      "phri-robot admittance: the joints (steps + 1 × joints) under admittance control from q0, one wrench (fx, fy, fz, tx, ty, tz in "
      "the world) per control step; gain: the diagonal of K_a (default 0.025 m/(N s) on forces, 0 on torques).");
  m.def(
      "damped_least_squares",
      [](const Eigen::MatrixXd& J_in, const Eigen::VectorXd& xdot, double damping) {
        const Eigen::Matrix<double, 6, Eigen::Dynamic> J = Shaped(J_in, 6, -1, "jacobian");
        Eigen::VectorXd qdot(J.cols());
        phri::CalcDampedLeastSquares(J, phri::Vector6d(Sized(xdot, 6, "xdot")), damping, qdot);
        return qdot;
      },
      py::arg("jacobian"), py::arg("xdot"), py::arg("damping") = 0.1, "q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ ẋ for a 6-D endpoint twist (linear first, then angular, in the world).");

}

}  // namespace bindings
