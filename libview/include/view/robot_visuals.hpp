#pragma once
/// @file
/// A robot as it looks: every link of a URDF with its <visual> elements (meshes found from
/// their package:// or relative names, boxes, cylinders, spheres), and the poses of all links
/// — the whole tree, not only the base-to-tip chain phri::RobotModel keeps — at joint values.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace view {

using Transform = Eigen::Isometry3d;

enum class VisualShape { kMesh, kBox, kCylinder, kSphere };

struct RobotVisual {
  int link = 0;
  Transform X_LV = Transform::Identity();  ///< the visual's origin in its link
  VisualShape shape = VisualShape::kMesh;
  std::string mesh_name;  ///< as the URDF names it
  std::string mesh_path;  ///< the file found for it, or "" (then drawn as a stand-in)
  Eigen::Vector3d size{1, 1, 1};  ///< mesh scale; box size; cylinder (radius, length, −); sphere (radius, −, −)
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
  bool has_colour = false;  ///< the URDF gave a material colour
};

struct RobotLink {
  std::string name;
  int parent = -1;            ///< parent link (−1 for the root); parents precede children
  std::string joint;          ///< the joint from the parent
  int joint_type = 0;         ///< 0 fixed, 1 revolute/continuous, 2 prismatic
  Transform X_PJ = Transform::Identity();  ///< joint frame in the parent link
  Eigen::Vector3d axis{0, 0, 1};
};

struct RobotVisualModel {
  std::string name;
  std::vector<RobotLink> links;
  std::vector<RobotVisual> visuals;
  std::vector<std::string> notes;  ///< meshes not found, or found under another extension
  int FindLink(const std::string& name) const;
};

/// Throws msk::ParseError naming the file for an unreadable or invalid URDF.
RobotVisualModel ReadRobotVisuals(const std::string& urdf_path);

/// X_WL of every link (W: the URDF's root link frame) for joint values by joint name; joints
/// not named are at 0.
void CalcLinkPoses(const RobotVisualModel& robot, const std::map<std::string, double>& joints, std::vector<Transform>& X_WL);

}  // namespace view
