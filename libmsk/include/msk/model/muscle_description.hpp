#pragma once
/// @file
/// What the model file says about muscles and the surfaces their paths wrap over. Path
/// geometry is computed in path/, forces in muscle/; this is only the description.

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "msk/core/frames.hpp"
#include "msk/model/function.hpp"
#include "msk/model/muscle_properties.hpp"

namespace msk {

enum class WrapShape { kCylinder, kSphere, kEllipsoid, kTorus };
const char* to_string(WrapShape shape);

/// How paths over wrap surfaces are placed and their lengths summed (docs/moment_arms.md).
/// - kOpenSim (default): the lengths OpenSim 4.6 reports (GeometryPath::getLength, MuscleAnalysis).
///   Each surface is wrapped by OpenSim's own rule, none of which is the shortest path:
///   cylinders by its apex-plane rule with its long-way turn and, on multi-wrap paths, its 0.1°
///   tangency slide; torus tubes at the point its search stops;
///   ellipsoids in the plane through its "hybrid" surface point with its tangent-point search
///   and surface polyline. The length is summed from the tangent-point locations as first read
///   in the realization: OpenSim caches a point's ground location at its first read and does not
///   refresh it when a later pass of the multi-wrap iteration moves the point, so its reported
///   length is not always the length of its own final path.
/// - kOpenSimPath: the same path, its true length.
/// - kShortest: every segment over a surface the geodesic of the allowed side (helices on
///   cylinders, the shortest plane section on ellipsoids, the true closest tube point on a
///   torus); the consistent geometric length, centimetres from OpenSim's where its rules differ.
enum class PathConvention { kOpenSim, kOpenSimPath, kShortest };
/// The convention of the path the muscle forces act along: a reported OpenSim length's own path.
inline PathConvention ForcePathConvention(PathConvention c) { return c == PathConvention::kOpenSim ? PathConvention::kOpenSimPath : c; }
/// "opensim", "opensim-path" or "shortest" (msk-ma --paths, Python's paths=); throws
/// std::invalid_argument naming the three for anything else.
PathConvention ParsePathConvention(const std::string& name);

/// The side of a surface a path may wrap over (OpenSim's quadrant "+y", "-x", …): the axis
/// (0, 1, 2) and its sign (±1), or unconstrained ("all": axis −1, sign 0). Parsed once, by
/// io/osim_file.cpp.
struct WrapQuadrant {
  int axis = -1;
  int sign = 0;
};

struct WrapObject {
  std::string name;
  WrapShape shape = WrapShape::kCylinder;
  int body = 0;
  Transform X_BW = Transform::Identity();  ///< surface frame W in body B (xyz_body_rotation, translation)
  Eigen::Vector3d xyz_body_rotation{0, 0, 0};  ///< the file's angles of X_BW's rotation (written back while they still give it)
  double radius = 0;                       ///< m (cylinder, sphere)
  double length = 0;                       ///< m (cylinder)
  Eigen::Vector3d dimensions{0, 0, 0};     ///< m, semi-axes (ellipsoid)
  double inner_radius = 0, outer_radius = 0;  ///< m (torus)
  WrapQuadrant quadrant;                   ///< "all" unless the file names one
  bool active = true;
  int source_line = 0;
};

enum class PathPointType { kFixed, kConditional, kMoving };

struct PathPoint {
  std::string name;
  PathPointType type = PathPointType::kFixed;
  int body = 0;
  Eigen::Vector3d location{0, 0, 0};  ///< p_BQ, m (fixed and conditional points)
  // Conditional: active while range_min <= q[coordinate] <= range_max.
  int coordinate = -1;
  double range_min = 0, range_max = 0;
  // Moving: location component k = location_functions[k](q[location_coordinates[k]]).
  std::array<Function, 3> location_functions;
  std::array<int, 3> location_coordinates{-1, -1, -1};
};

struct PathWrap {
  int wrap_object = -1;  ///< index into Model::wrap_objects
  std::string method = "hybrid";  ///< ellipsoid wrap method: hybrid, midpoint, axial
  int range_begin = -1, range_end = -1;  ///< 1-based path point indices, -1 = whole path
};

/// A GeometryPath: its points in order and the wrap surfaces it may touch.
struct PathDescription {
  std::vector<PathPoint> points;
  std::vector<PathWrap> wraps;
};

/// The muscle classes an OpenSim model may use. Paths (lengths, moment arms) work for all;
/// force–length–velocity laws exist for Millard2012EquilibriumMuscle and Thelen2003Muscle, and
/// the others are refused by name where a force law is needed (muscle/force_law.hpp).
enum class MuscleModel {
  kMillard2012Equilibrium,
  kThelen2003,
  kRigidTendon,
  kDeGrooteFregly2016,
  kSchutte1993,  ///< Schutte1993Muscle_Deprecated
  kDelp1990,     ///< Delp1990Muscle_Deprecated
};
const char* to_string(MuscleModel model);

struct Muscle {
  std::string name;
  MuscleModel model = MuscleModel::kMillard2012Equilibrium;
  double max_isometric_force = 1000;   ///< N (OpenSim Muscle's default when the file leaves it out)
  double optimal_fiber_length = 0.1;   ///< m (OpenSim's default)
  double tendon_slack_length = 0.2;    ///< m (OpenSim's default)
  double pennation_angle_at_optimal = 0;  ///< rad
  double max_contraction_velocity = 10;   ///< optimal fibre lengths per second
  bool ignore_tendon_compliance = false;
  bool applies_force = true;
  /// The properties the force laws and optimisation use (model/muscle_properties.hpp), and the
  /// Millard curve elements' (whatever the muscle's class: the file may carry them).
  PropertySet<MuscleProperty> settings;
  MillardCurveProperties millard_curves;
  /// Every other scalar property of the muscle element, kept for writing the model back: numbers
  /// and text (flags "true"/"false", enumerations) by tag, other curve elements' scalar
  /// properties by element and tag, and function-valued properties (the deprecated muscles' and
  /// RigidTendonMuscle's curves) by tag. Nothing reads these but io/.
  std::map<std::string, double> properties;
  std::map<std::string, std::string> text;
  std::map<std::string, std::map<std::string, double>> curves;
  std::map<std::string, Function> functions;
  PathDescription path;
  int source_line = 0;
};

}  // namespace msk
