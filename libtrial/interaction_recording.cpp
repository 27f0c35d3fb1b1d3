#include "trial/interaction_recording.hpp"

#include <filesystem>
#include <stdexcept>

#include "msk/core/table.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/storage_file.hpp"
#include "phri/handle/hand_wrench.hpp"
#include "phri/io/urdf_file.hpp"
#include "phri/robot/kinematics.hpp"
#include "trial/manifest.hpp"

namespace trial {

void WriteInteractionRecording(const std::string& folder, const InteractionRecording& r) {
  namespace fs = std::filesystem;
  const phri::RobotModel robot = phri::ReadUrdf(r.robot_model, r.base_link, r.tip_link);
  const Eigen::Index N = r.time.size();
  if (r.joints.rows() != N || r.joints.cols() != robot.num_joints() || r.force.rows() != N || r.force.cols() != 3 ||
      (r.truth.size() && (r.truth.rows() != N || r.truth.cols() != 3)))
    throw std::invalid_argument("interaction recording: time (" + std::to_string(N) + "), joints (N x " + std::to_string(robot.num_joints()) +
                                "), force (N x 3) and truth (N x 3, optional) do not fit");
  if (N < 4) throw std::invalid_argument("interaction recording: at least 4 samples");
  // A massless handle whose sensor and grip point are the tip frame: the reading is the hand's
  // force in that frame, and reading it back removes nothing.
  phri::HandleDescription handle;
  handle.name = "massless_handle";
  phri::RobotWorkspace ws(robot);
  msk::Table joints, wrench;
  joints.name = "robot joints";
  wrench.name = "wrench";
  joints.in_degrees = wrench.in_degrees = false;
  joints.time = wrench.time = r.time;
  for (const phri::RobotJoint& j : robot.joints) joints.labels.push_back(j.name);
  joints.values = r.joints;
  wrench.labels = {"fx", "fy", "fz", "tx", "ty", "tz"};
  wrench.values.resize(N, 6);
  for (Eigen::Index k = 0; k < N; ++k) {
    phri::CalcRobotKinematics(robot, ws, r.joints.row(k).transpose());
    const phri::HandleState hs = phri::CalcHandleState(handle, ws.X_WE, phri::FrameMotion{});
    phri::Wrench hand;
    hand.force = r.force.row(k).transpose();
    hand.point = hs.X_WS.translation();
    wrench.values.row(k) = phri::SensorReadingFromHandWrench(handle, hs, hand, robot.gravity).transpose();
  }
  TrialManifest m;
  m.robot_model = fs::absolute(r.robot_model).string();
  m.base_link = r.base_link;
  m.tip_link = r.tip_link;
  m.handle = "handle.json";
  m.robot_joints = "robot_joints.sto";
  m.wrench = "wrench.sto";
  m.robot_rate = m.wrench_rate = r.rate;
  m.has_movement = r.whole_movement;
  m.movement_start = r.time[0];
  m.movement_end = r.time[N - 1];
  msk::StagedOutputs out;
  const fs::path dir(folder);
  fs::create_directories(dir);
  if (r.truth.size()) {
    m.truth["grip_point"] = "truth_grip_point.sto";
    msk::Table g;
    g.name = "true grip point";
    g.in_degrees = false;
    g.time = r.time;
    g.labels = {"x", "y", "z"};
    g.values = r.truth;
    out.Stage((dir / "truth_grip_point.sto").string(), [&](std::ostream& o) { msk::WriteStorage(o, g); });
  }
  out.Stage((dir / "robot_joints.sto").string(), [&](std::ostream& o) { msk::WriteStorage(o, joints); });
  out.Stage((dir / "wrench.sto").string(), [&](std::ostream& o) { msk::WriteStorage(o, wrench); });
  out.Stage((dir / "handle.json").string(), [&](std::ostream& o) {
    o << "{\n  \"name\": \"massless_handle\",\n  \"notes\": \"A handle of no mass with sensor and grip point at the robot's tip: the readings are the "
         "hand's own force.\",\n  \"sensor_in_endpoint\": { \"xyz\": [0, 0, 0], \"rpy\": [0, 0, 0] },\n  \"mass\": 0,\n  \"mass_center\": [0, 0, 0],\n"
         "  \"inertia\": { \"ixx\": 0, \"iyy\": 0, \"izz\": 0, \"ixy\": 0, \"ixz\": 0, \"iyz\": 0 },\n  \"grip_point\": [0, 0, 0]\n}\n";
  });
  out.Stage((dir / "trial.json").string(), [&](std::ostream& o) { WriteTrialManifest(o, m); });
  out.Commit();
}

}  // namespace trial
