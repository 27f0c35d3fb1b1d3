#include "phri/io/urdf_file.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

#include "phri/core/error.hpp"

namespace phri {
namespace {

Transform ToTransform(const urdf::Pose& p) {
  Transform X = Transform::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

bool IsMovable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
}

// Accumulates mass properties expressed in one body frame.
struct MassSum {
  double mass = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  std::vector<std::pair<double, Eigen::Vector3d>> points;  // (mass, com) of each part
  std::vector<Eigen::Matrix3d> central;                    // each part's inertia about its com, in B

  void Add(const urdf::Link& link, const Transform& X_BL) {
    if (!link.inertial) return;
    const auto& in = *link.inertial;
    const Transform X_BI = X_BL * ToTransform(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    mass += in.mass;
    first_moment += in.mass * X_BI.translation();
    points.emplace_back(in.mass, X_BI.translation());
    central.push_back(X_BI.linear() * I * X_BI.linear().transpose());
  }

  RobotBodyInertia Result() const {
    RobotBodyInertia r;
    r.mass = mass;
    if (mass <= 0) return r;
    r.mass_center = first_moment / mass;
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector3d d = points[k].second - r.mass_center;  // parallel-axis theorem
      r.inertia_about_mass_center += central[k] + points[k].first * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    return r;
  }
};

}  // namespace

RobotModel ReadUrdf(const std::string& path, const std::string& base_link, const std::string& tip_link) {
  if (!std::filesystem::exists(path)) throw ParseError(path, "cannot open URDF file for reading");
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
  if (!urdf) throw ParseError(path, "not a valid URDF robot description (urdfdom could not parse it)");
  auto link_names = [&]() {
    std::vector<std::string> names;
    for (const auto& [name, l] : urdf->links_) names.push_back(name);
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    return all;
  };
  const urdf::LinkConstSharedPtr base = urdf->getLink(base_link);
  const urdf::LinkConstSharedPtr tip = urdf->getLink(tip_link);
  if (!base) throw ParseError(path, "no link '" + base_link + "'; links are: " + link_names());
  if (!tip) throw ParseError(path, "no link '" + tip_link + "'; links are: " + link_names());

  // Chain of joints from the tip up to the base.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = tip; l != base; l = l->getParent()) {
    if (!l->parent_joint) throw ParseError(path, "link '" + tip_link + "' is not below link '" + base_link + "'");
    chain.push_back(l->parent_joint);
  }
  std::reverse(chain.begin(), chain.end());

  RobotModel model;
  model.name = urdf->getName();
  model.base_link = base_link;
  model.tip_link = tip_link;
  std::set<std::string> chain_movable;
  for (const auto& j : chain)
    if (IsMovable(*j)) chain_movable.insert(j->name);

  Transform pending = Transform::Identity();  // fixed placements since the last moving body
  std::vector<std::string> body_links;
  for (const auto& j : chain) {
    const Transform X = ToTransform(j->parent_to_joint_origin_transform);
    if (!IsMovable(*j)) {
      if (j->type != urdf::Joint::FIXED)
        throw ParseError(path, "joint '" + j->name + "' on the chain is of a type this reader does not model (floating/planar)");
      pending = pending * X;
      continue;
    }
    RobotJoint rj;
    rj.name = j->name;
    rj.type = j->type == urdf::Joint::PRISMATIC ? RobotJointType::kPrismatic : RobotJointType::kRevolute;
    rj.X_PJ = pending * X;
    rj.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized();
    if (j->limits && j->type != urdf::Joint::CONTINUOUS) {
      rj.lower = j->limits->lower;
      rj.upper = j->limits->upper;
    } else {
      rj.lower = -std::numeric_limits<double>::infinity();
      rj.upper = std::numeric_limits<double>::infinity();
    }
    if (j->limits) {
      rj.velocity_limit = j->limits->velocity;
      rj.effort_limit = j->limits->effort;
    }
    model.joints.push_back(rj);
    body_links.push_back(j->child_link_name);
    pending = Transform::Identity();
  }
  if (model.joints.empty()) throw ParseError(path, "no movable joint between '" + base_link + "' and '" + tip_link + "'");
  model.X_BE = pending;

  // Fold every rigidly attached link into its moving body.
  for (const std::string& body_name : body_links) {
    MassSum sum;
    std::vector<std::pair<urdf::LinkConstSharedPtr, Transform>> stack{{urdf->getLink(body_name), Transform::Identity()}};
    while (!stack.empty()) {
      auto [link, X_BL] = stack.back();
      stack.pop_back();
      sum.Add(*link, X_BL);
      for (const auto& cj : link->child_joints) {
        if (chain_movable.count(cj->name)) continue;  // the next moving body starts here
        // Off-chain movable joints are held at 0, so every child is a rigid placement.
        stack.emplace_back(urdf->getLink(cj->child_link_name), X_BL * ToTransform(cj->parent_to_joint_origin_transform));
      }
    }
    model.bodies.push_back(sum.Result());
  }
  return model;
}

}  // namespace phri
