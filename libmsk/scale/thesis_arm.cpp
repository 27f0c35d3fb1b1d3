#include "msk/scale/thesis_arm.hpp"

#include <stdexcept>

#include "msk/model/kinematics.hpp"
#include "msk/model/model_edits.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/scale/model_scaling.hpp"

namespace msk {
namespace {

// A joint's centre in ground at the default pose, as the end of a segment: the origin of its
// frame on the distal body (`child`, the segment it moves) or on the proximal body (the segment
// that carries it). The two differ where the joint translates.
Eigen::Vector3d JointCentre(const Model& model, const KinematicsWorkspace& ws, const std::string& name, bool child) {
  const Joint& j = model.joints[static_cast<size_t>(model.GetJoint(name))];  // throws listing the joints
  return child ? ws.X_GB[static_cast<size_t>(j.child_body)] * j.X_BM.translation() : ws.X_GB[static_cast<size_t>(j.parent_body)] * j.X_PF.translation();
}

}  // namespace

double JointCentreDistance(const Model& model, const std::string& a, const std::string& b) {
  KinematicsWorkspace ws(model);
  CalcBodyPoses(model, ws, model.DefaultCoordinates());
  return (JointCentre(model, ws, a, true) - JointCentre(model, ws, b, false)).norm();
}

ThesisArm MakeThesisArm(const Model& mobl, const ThesisArmInputs& in) {
  if (!(in.humerus_length > 0) || !(in.forearm_length > 0) || !(in.hand_length > 0)) throw std::invalid_argument("segment lengths must be positive");
  if (!(in.body_mass > 0)) throw std::invalid_argument("body mass must be positive");
  ThesisArm out;
  // 1. Five degrees of freedom (§5.3.6): the thorax held where it is, neutral pronation and no
  //    deviation. First, so that the segments are measured in the posture the model keeps.
  std::map<std::string, double> lock = {{"pro_sup", 0.0}, {"deviation", 0.0}};
  for (const char* c : {"r_x", "r_y", "r_z", "t_x", "t_y", "t_z"})
    if (mobl.FindCoordinate(c) >= 0) lock[c] = mobl.coordinates[static_cast<size_t>(mobl.GetCoordinate(c))].default_value;
  const Model locked = LockCoordinates(mobl, lock);

  // 2. Geometry (Appendix A): the humerus to its measured length, the ulna to the forearm's and
  //    the radius in proportion to the ulna; uniform factors, OpenSim's scaling rules.
  out.humerus_factor = in.humerus_length / JointCentreDistance(locked, "shoulder2", "elbow");
  out.forearm_factor = in.forearm_length / JointCentreDistance(locked, "elbow", "radiocarpal");
  ScaleModelOptions keep_mass;
  keep_mass.preserve_mass_distribution = true;  // replaced below
  Model m = ScaleModel(locked, {{"humerus", Eigen::Vector3d::Constant(out.humerus_factor)}, {"ulna", Eigen::Vector3d::Constant(out.forearm_factor)},
                              {"radius", Eigen::Vector3d::Constant(out.forearm_factor)}},
                       keep_mass);

  // 3. Mass properties (§5.1 modification 1): anthropometry on the humerus, radius and hand,
  //    1e-8 on every other body.
  KinematicsWorkspace ws(m);
  CalcBodyPoses(m, ws, m.DefaultCoordinates());
  const Eigen::Vector3d shoulder = JointCentre(m, ws, "shoulder2", true), elbow_on_humerus = JointCentre(m, ws, "elbow", false);
  const Eigen::Vector3d elbow = JointCentre(m, ws, "elbow", true), wrist = JointCentre(m, ws, "radiocarpal", false);
  const Eigen::Vector3d hand_start = JointCentre(m, ws, "radiocarpal", true);
  const Eigen::Vector3d hand_end = hand_start + in.hand_length * (wrist - elbow).normalized();  // the hand in line with the forearm
  for (size_t b = 1; b < m.bodies.size(); ++b) {
    m.bodies[b].mass = 1e-8;
    m.bodies[b].inertia = 1e-8 * Eigen::Matrix3d::Identity();
  }
  auto set = [&](const char* body, const char* segment, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
    const int b = m.GetBody(body);
    const Transform X_BG = ws.X_GB[static_cast<size_t>(b)].inverse();
    const SegmentMass s = SegmentMassProperties(DeLevaSegment(segment, in.sex), in.body_mass, X_BG * p0, X_BG * p1);
    m = SetBodyMassProperties(std::move(m), body, s.mass, s.mass_center, s.inertia);
  };
  set("humerus", "upper_arm", shoulder, elbow_on_humerus);
  set("radius", "forearm", elbow, wrist);
  set("hand", "hand", hand_start, hand_end);

  // 4. The muscles that act on none of them go, except the grip's FDP and EDC groups.
  const std::vector<std::string> dofs = {"elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "flexion"};
  std::vector<std::vector<int>> moves;
  for (const std::string& d : dofs) moves.push_back(CoordinateMovesBodies(m, m.GetCoordinate(d)));
  for (const Muscle& mu : m.muscles) {
    bool acts = mu.name.rfind("FDP", 0) == 0 || mu.name.rfind("EDC", 0) == 0;
    for (const auto& mv : moves) acts = acts || PathDependsOn(m, mu.path, mv);
    if (!acts) out.removed_muscles.push_back(mu.name);
  }
  out.model = RemoveMuscles(std::move(m), out.removed_muscles);
  out.model.name = mobl.name + "_thesis_arm";
  return out;
}

}  // namespace msk
