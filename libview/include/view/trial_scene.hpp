#pragma once
/// @file
/// The pieces of a trial's scene, each added to a Scene whose `times` are already set (one
/// frame per time, s from the first frame): the arm (bones from the model's geometry, model
/// markers, muscles along their wrapped paths coloured by activation, experimental markers),
/// the robot (its links' meshes from the URDF, the handle on its endpoint) and the loads on the
/// hand (arrows). Each adds one root node named for what it holds: "arm", "markers",
/// "robot", "loads".

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/io/model_geometry_file.hpp"
#include "msk/model/model.hpp"
#include "view/robot_visuals.hpp"
#include "view/scene.hpp"

namespace view {

struct SceneOptions {
  double muscle_radius = 0.0035;  ///< m, the tube drawn along a muscle path
  double marker_radius = 0.008;   ///< m
  double newtons_per_metre = 0;    ///< load arrow length: |F| / this; 0: the largest load is drawn 0.25 m long
  int wrap_arc_points = 6;         ///< points drawn along a wrap surface between its tangent points
};

/// What the builders noticed (meshes missing and what stood in, unknown names).
struct SceneNotes {
  std::vector<std::string> lines;
  int meshes_drawn = 0, meshes_missing = 0;
};

struct ArmMotion {
  const msk::Model* model = nullptr;
  std::string osim_path;                       ///< where the model's mesh names are looked up from
  std::vector<std::string> geometry_dirs;      ///< more folders to look in (msk::FindMeshFile)
  Eigen::MatrixXd q;                           ///< frames × coordinates (SI, couplers applied)
  /// frames × muscles in model order, activations in [0, 1]; NaN (or an empty matrix): unknown,
  /// drawn in the neutral colour.
  Eigen::MatrixXd activation;
};

/// Bones, model markers and muscles. The colour of a muscle runs from blue-grey (a = 0) to red
/// (a = 1) through √a; the per-frame value rides in its material's extras (scene.hpp).
void AddArm(Scene& scene, const ArmMotion& arm, const SceneOptions& options, SceneNotes& notes);

/// Experimental markers (positions in ground, m; NaN = not seen, drawn hidden), one matrix per
/// scene frame with a column per name.
void AddMarkers(Scene& scene, const std::vector<std::string>& names, const std::vector<Eigen::Matrix3Xd>& p_G, const SceneOptions& options);

struct RobotMotion {
  const RobotVisualModel* robot = nullptr;
  Transform X_GW = Transform::Identity();   ///< the URDF's root frame in the arm's ground
  std::vector<std::string> joint_names;
  Eigen::MatrixXd joints;                   ///< frames × joint_names (rad, m)
  /// The handle: drawn on `tip_link` when set. X_ES: sensor frame in the tip link frame;
  /// grip point in S.
  std::string tip_link;
  bool has_handle = false;
  Transform X_ES = Transform::Identity();
  Eigen::Vector3d grip_point{0, 0, 0};
};

void AddRobot(Scene& scene, const RobotMotion& robot, SceneNotes& notes);

/// Arrows for forces on the arm: per scene frame, column k is force k (N, in ground) applied
/// at point k (m, in ground).
void AddLoads(Scene& scene, const std::vector<std::string>& names, const std::vector<Eigen::Matrix3Xd>& force,
              const std::vector<Eigen::Matrix3Xd>& point, const SceneOptions& options);

/// The TRS track values that put a unit +y segment from a to b (radius r): rotation taking +y
/// to b − a, scale (r, |b − a|, r). Shared by muscles and arrows.
void SegmentPose(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, Eigen::Quaterniond& rotation, Eigen::Vector3d& scale);

}  // namespace view
