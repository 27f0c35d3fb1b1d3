#pragma once
/// @file
/// The musculoskeletal model description (docs/requirements.md §1): bodies, joints as spatial transforms,
/// coordinates, coupler constraints, markers and muscles, as read from an OpenSim 4 model.
/// Immutable once loaded and cheap to share across threads; everything that changes per
/// frame lives in a Workspace (kinematics.hpp).

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "msk/core/frames.hpp"
#include "msk/model/actuator.hpp"
#include "msk/model/attached_geometry.hpp"
#include "msk/model/coordinate_limit_force.hpp"
#include "msk/model/function.hpp"
#include "msk/model/muscle_description.hpp"

namespace msk {

struct Body {
  std::string name;
  double mass = 0;                       ///< kg
  Eigen::Vector3d mass_center{0, 0, 0};  ///< m, in B
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg·m², about the mass centre, in B
  int source_line = 0;                   ///< line in the .osim (0 for ground)
};

enum class MotionType { kRotational, kTranslational, kCoupled };
const char* to_string(MotionType type);

struct Coordinate {
  std::string name;
  int joint = -1;
  MotionType motion_type = MotionType::kRotational;
  double default_value = 0;  ///< rad or m
  double range_min = 0, range_max = 0;
  bool locked = false;
  bool clamped = false;
  bool prescribed = false;
  int coupler = -1;  ///< index of the coupler constraint that makes this coordinate dependent, or -1
};

/// One of the six axes of a spatial transform: a rotation about, or translation along,
/// `axis` (unit, in F) by function(q[coordinate]); coordinate -1 means the function's value
/// at 0 (a constant axis).
struct TransformAxis {
  Eigen::Vector3d axis{1, 0, 0};       ///< unit (OpenSim normalises the file's axis too)
  Eigen::Vector3d file_axis{0, 0, 0};  ///< as the file gives it, written back while it still normalises to `axis`
  int coordinate = -1;
  Function function = Function::Constant(0.0);
};

enum class JointType { kCustom, kWeld, kPin, kSlider, kUniversal, kGimbal, kBall, kFree, kPlanar };
const char* to_string(JointType type);

/// A joint as OpenSim's CustomJoint: X_FM = rotations about axes 0,1,2 applied in order (each
/// about its axis in the frame produced by the previous ones), then translation
/// Σ f_k·axis_k (k = 3,4,5) expressed in F. Other joint types are stored in this form.
struct Joint {
  std::string name;
  JointType type = JointType::kCustom;
  int parent_body = 0;  ///< index into Model::bodies (0 = ground)
  int child_body = 0;
  Transform X_PF = Transform::Identity();  ///< parent offset frame F in the parent body
  Transform X_BM = Transform::Identity();  ///< child offset frame M in the child body
  /// The file's body-fixed x-y-z angles of X_PF's and X_BM's rotations, kept so that a written
  /// model holds the same numbers (io/osim_writer.cpp writes them while they still give the rotation).
  Eigen::Vector3d orientation_in_parent{0, 0, 0}, orientation_in_child{0, 0, 0};
  std::array<TransformAxis, 6> axes;
  std::vector<int> coordinates;  ///< coordinates owned by the joint, in file order
  int source_line = 0;
};

/// q[dependent] = scale_factor · function(q[independent]) (OpenSim CoordinateCouplerConstraint).
struct CouplerConstraint {
  std::string name;
  int dependent = -1;
  int independent = -1;
  Function function;
  double scale_factor = 1.0;
  int source_line = 0;
};

struct Marker {
  std::string name;
  int body = 0;
  Eigen::Vector3d location{0, 0, 0};  ///< p_BQ, m
  bool fixed = false;
};

/// The passive forces the reader keeps but the dynamics do not apply yet (ForcesNotApplied
/// names them); CoordinateLimitForces are typed (coordinate_limit_force.hpp).
enum class PassiveForceType { kLigament, kPathSpring, kPointToPointSpring, kBushingForce };
const char* to_string(PassiveForceType type);  ///< OpenSim's element name

/// A PhysicalOffsetFrame a force owns (a BushingForce's two frames): fixed in `body` at X_BF.
struct ForceFrame {
  std::string name;
  int body = 0;
  Transform X_BF = Transform::Identity();
  Eigen::Vector3d xyz{0, 0, 0};  ///< the file's body-fixed x-y-z angles of X_BF's rotation (written back while they still give it)
};

/// Forces in the model that are neither muscles, actuators nor coordinate limit forces:
/// ligaments, path and point springs, bushings, kept with their numeric properties.
struct OtherForce {
  std::string name;
  PassiveForceType type = PassiveForceType::kLigament;
  bool applies_force = true;                      ///< OpenSim's appliesForce (and not isDisabled)
  std::optional<double> resting_length;           ///< m, a Ligament's or PathSpring's length at rest (scaled with its path)
  std::map<std::string, double> properties;       ///< other scalar numeric properties by tag (written back by io/)
  std::map<std::string, std::string> text;        ///< other scalar properties (e.g. coordinate)
  std::map<std::string, Function> functions;      ///< function-valued properties by tag
  PathDescription path;                           ///< empty unless the force has a GeometryPath
  std::vector<ForceFrame> frames;                 ///< its own offset frames, which its sockets (in `text`) may name
  int source_line = 0;
};

struct Model {
  std::string name;
  std::string source_file;
  Eigen::Vector3d gravity{0, -9.80665, 0};  ///< m/s², in G
  std::vector<Body> bodies;                 ///< [0] is ground
  std::vector<Joint> joints;                ///< ordered so that every parent precedes its child
  std::vector<Coordinate> coordinates;      ///< the order of the generalized coordinate vector q
  std::vector<CouplerConstraint> couplers;
  std::vector<Marker> markers;
  std::vector<WrapObject> wrap_objects;
  std::vector<Muscle> muscles;
  std::vector<OtherForce> other_forces;
  std::vector<CoordinateLimitForce> coordinate_limit_forces;
  std::vector<Actuator> actuators;    ///< non-muscle actuators (CoordinateActuator, PointActuator, …)
  std::vector<AttachedGeometry> geometry;  ///< what the model shows (bones); not used by the analyses
  std::vector<std::string> warnings;  ///< ignored elements noted while reading
  PathConvention path_convention = PathConvention::kOpenSim;  ///< how a PathWorkspace made for the model wraps paths, unless told otherwise

  int num_coordinates() const { return static_cast<int>(coordinates.size()); }
  int num_bodies() const { return static_cast<int>(bodies.size()); }
  /// Joint whose child is `body`, or -1 for ground (set by Finalize).
  std::vector<int> joint_of_body;
  /// Couplers in evaluation order (set by Finalize).
  std::vector<int> coupler_order;

  // Lookups by name: -1 when absent; the Get… forms throw std::invalid_argument listing the names.
  int FindBody(const std::string& name) const;
  int FindCoordinate(const std::string& name) const;
  int FindMarker(const std::string& name) const;
  int FindMuscle(const std::string& name) const;
  int FindJoint(const std::string& name) const;
  int GetBody(const std::string& name) const;
  int GetCoordinate(const std::string& name) const;
  int GetMarker(const std::string& name) const;
  int GetMuscle(const std::string& name) const;
  int GetJoint(const std::string& name) const;

  /// Coordinates that are neither coupler-dependent nor locked: what IK solves for.
  std::vector<int> IndependentCoordinates() const;
  /// q with every coordinate at its default value and the couplers applied.
  Eigen::VectorXd DefaultCoordinates() const;
  /// Rebuilds joint_of_body and checks the tree; called by the readers and edits.
  void Finalize();
};

}  // namespace msk
