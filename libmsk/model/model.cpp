#include "msk/model/model.hpp"

#include <stdexcept>

#include "msk/model/kinematics.hpp"

namespace msk {
namespace {

template <class T>
int FindByName(const std::vector<T>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

template <class T>
int GetByName(const std::vector<T>& items, const std::string& name, const char* what) {
  const int i = FindByName(items, name);
  if (i >= 0) return i;
  std::string all;
  for (const auto& it : items) all += (all.empty() ? "" : ", ") + it.name;
  throw std::invalid_argument(std::string("no ") + what + " '" + name + "'; " + what + "s are: " + all);
}

}  // namespace

const char* to_string(MotionType type) {
  switch (type) {
    case MotionType::kRotational: return "Rotational";
    case MotionType::kTranslational: return "Translational";
    case MotionType::kCoupled: return "Coupled";
  }
  return "?";
}

const char* to_string(PassiveForceType type) {
  switch (type) {
    case PassiveForceType::kLigament: return "Ligament";
    case PassiveForceType::kPathSpring: return "PathSpring";
    case PassiveForceType::kPointToPointSpring: return "PointToPointSpring";
    case PassiveForceType::kBushingForce: return "BushingForce";
  }
  return "?";
}

const char* to_string(JointType type) {
  switch (type) {
    case JointType::kCustom: return "CustomJoint";
    case JointType::kWeld: return "WeldJoint";
    case JointType::kPin: return "PinJoint";
    case JointType::kSlider: return "SliderJoint";
    case JointType::kUniversal: return "UniversalJoint";
    case JointType::kGimbal: return "GimbalJoint";
    case JointType::kBall: return "BallJoint";
    case JointType::kFree: return "FreeJoint";
    case JointType::kPlanar: return "PlanarJoint";
  }
  return "?";
}

const char* to_string(WrapShape shape) {
  switch (shape) {
    case WrapShape::kCylinder: return "WrapCylinder";
    case WrapShape::kSphere: return "WrapSphere";
    case WrapShape::kEllipsoid: return "WrapEllipsoid";
    case WrapShape::kTorus: return "WrapTorus";
  }
  return "?";
}

const char* to_string(ActuatorType type) {
  switch (type) {
    case ActuatorType::kCoordinate: return "CoordinateActuator";
    case ActuatorType::kPoint: return "PointActuator";
    case ActuatorType::kTorque: return "TorqueActuator";
    case ActuatorType::kPath: return "PathActuator";
  }
  return "?";
}

const char* to_string(MuscleModel model) {
  switch (model) {
    case MuscleModel::kMillard2012Equilibrium: return "Millard2012EquilibriumMuscle";
    case MuscleModel::kThelen2003: return "Thelen2003Muscle";
    case MuscleModel::kRigidTendon: return "RigidTendonMuscle";
    case MuscleModel::kDeGrooteFregly2016: return "DeGrooteFregly2016Muscle";
    case MuscleModel::kSchutte1993: return "Schutte1993Muscle_Deprecated";
    case MuscleModel::kDelp1990: return "Delp1990Muscle_Deprecated";
  }
  return "?";
}

int Model::FindBody(const std::string& n) const { return FindByName(bodies, n); }
int Model::FindCoordinate(const std::string& n) const { return FindByName(coordinates, n); }
int Model::FindMarker(const std::string& n) const { return FindByName(markers, n); }
int Model::FindMuscle(const std::string& n) const { return FindByName(muscles, n); }
int Model::FindJoint(const std::string& n) const { return FindByName(joints, n); }
int Model::GetBody(const std::string& n) const { return GetByName(bodies, n, "body"); }
int Model::GetCoordinate(const std::string& n) const { return GetByName(coordinates, n, "coordinate"); }
int Model::GetMarker(const std::string& n) const { return GetByName(markers, n, "marker"); }
int Model::GetMuscle(const std::string& n) const { return GetByName(muscles, n, "muscle"); }
int Model::GetJoint(const std::string& n) const { return GetByName(joints, n, "joint"); }

std::vector<int> Model::IndependentCoordinates() const {
  std::vector<int> out;
  for (int i = 0; i < num_coordinates(); ++i)
    if (coordinates[i].coupler < 0 && !coordinates[i].locked) out.push_back(i);
  return out;
}

Eigen::VectorXd Model::DefaultCoordinates() const {
  Eigen::VectorXd q(num_coordinates());
  for (int i = 0; i < num_coordinates(); ++i) q[i] = coordinates[i].default_value;
  ApplyCouplers(*this, q);
  return q;
}

void Model::Finalize() {
  joint_of_body.assign(bodies.size(), -1);
  for (size_t j = 0; j < joints.size(); ++j) joint_of_body[joints[j].child_body] = static_cast<int>(j);
  coupler_order.clear();
  // Couplers in an order where every independent coordinate is final before it is used
  // (a dependent coordinate may itself drive another coupler).
  std::vector<char> done(couplers.size(), 0);
  for (size_t pass = 0; pass < couplers.size(); ++pass) {
    for (size_t c = 0; c < couplers.size(); ++c) {
      if (done[c]) continue;
      const int src = coordinates[couplers[c].independent].coupler;
      if (src < 0 || done[src]) {
        done[c] = 1;
        coupler_order.push_back(static_cast<int>(c));
      }
    }
  }
  if (coupler_order.size() != couplers.size())
    throw std::invalid_argument("coordinate couplers form a cycle; every dependent coordinate must follow from independent ones");
}

PathConvention ParsePathConvention(const std::string& name) {
  if (name == "opensim") return PathConvention::kOpenSim;
  if (name == "opensim-path") return PathConvention::kOpenSimPath;
  if (name == "shortest") return PathConvention::kShortest;
  throw std::invalid_argument("paths '" + name + "': use opensim, opensim-path or shortest");
}

}  // namespace msk
