#include "phri/io/urdf_file.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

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

// urdfdom reports through console_bridge on stderr, several lines per problem. While it parses,
// its messages are collected here instead, to be folded into the one error line.
class CapturedMessages : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) lines.push_back(text);
  }
  std::string Joined() const {
    std::string all;
    for (const auto& l : lines) all += (all.empty() ? "" : "; ") + l;
    return all;
  }
  std::vector<std::string> lines;
};

// What urdfdom does not check, checked first on the document itself: nesting depth (its XML
// parser recurses, so a deeply nested file overflows the stack), the link/joint graph (a cycle
// or a link with two parents makes its tree building run away), and that every number it will
// read is finite (it drops a link's inertia on mass="nan" with only a message).
void CheckUrdfDocument(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw ParseError(path, doc.ErrorLineNum(), 0, std::string("malformed XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "unreadable"));
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (!robot || std::strcmp(robot->Name(), "robot") != 0) throw ParseError(path, "not a URDF: the root element must be <robot>");
  constexpr int kMaxDepth = 32;
  constexpr size_t kMaxLinks = 10000;
  // Depth and numbers, element by element (iteratively: no recursion of our own).
  std::vector<std::pair<const tinyxml2::XMLElement*, int>> stack{{robot, 1}};
  static const char* kNumeric[] = {"xyz", "rpy", "value", "ixx", "ixy", "ixz", "iyy", "iyz", "izz", "lower", "upper",
                                   "effort", "velocity", "damping", "friction", "radius", "length", "size", "scale"};
  while (!stack.empty()) {
    const auto [e, depth] = stack.back();
    stack.pop_back();
    if (depth > kMaxDepth) throw ParseError(path, e->GetLineNum(), 0, "elements nested deeper than " + std::to_string(kMaxDepth) + " levels");
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (std::find_if(std::begin(kNumeric), std::end(kNumeric), [&](const char* n) { return std::strcmp(n, a->Name()) == 0; }) == std::end(kNumeric))
        continue;
      std::istringstream in(a->Value());
      std::string word;
      while (in >> word) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end || !(std::abs(v) <= 1e9))
          throw ParseError(path, e->GetLineNum(), 0,
                           "<" + std::string(e->Name()) + " " + a->Name() + "=\"" + (word.size() > 40 ? word.substr(0, 40) + "…" : word) +
                               "\">: expected finite numbers within ±1e9");
      }
    }
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.emplace_back(c, depth + 1);
  }
  // The joint graph: every child link with one parent, and no cycle.
  std::set<std::string> links;
  std::map<std::string, std::string> parent_of;
  for (const tinyxml2::XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (const char* n = l->Attribute("name")) links.insert(n);
  if (links.size() > kMaxLinks) throw ParseError(path, "more than " + std::to_string(kMaxLinks) + " links");
  for (const tinyxml2::XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* pe = j->FirstChildElement("parent");
    const tinyxml2::XMLElement* ce = j->FirstChildElement("child");
    const char* pl = pe ? pe->Attribute("link") : nullptr;
    const char* cl = ce ? ce->Attribute("link") : nullptr;
    if (!pl || !cl) continue;  // urdfdom names the missing part
    if (parent_of.count(cl))
      throw ParseError(path, j->GetLineNum(), 0, "link '" + std::string(cl) + "' is the child of two joints");
    parent_of[cl] = pl;
  }
  for (const auto& [child, parent] : parent_of) {
    std::string at = child;
    for (size_t steps = 0; parent_of.count(at); ++steps) {
      at = parent_of.at(at);
      if (at == child || steps > parent_of.size()) throw ParseError(path, "the joints form a cycle through link '" + child + "'");
    }
  }
}

}  // namespace

RobotModel ReadUrdf(const std::string& path, const std::string& base_link, const std::string& tip_link) {
  if (!std::filesystem::exists(path)) throw ParseError(path, "cannot open URDF file for reading");
  CheckUrdfDocument(path);
  urdf::ModelInterfaceSharedPtr urdf;
  CapturedMessages messages;
  {
    // console_bridge's handler is process-wide: one parse at a time swaps it.
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    console_bridge::useOutputHandler(&messages);
    urdf = urdf::parseURDFFile(path);
    console_bridge::restorePreviousOutputHandler();
  }
  if (!urdf) throw ParseError(path, "not a valid URDF robot description: " + (messages.lines.empty() ? std::string("urdfdom could not parse it") : messages.Joined()));
  if (!messages.lines.empty()) throw ParseError(path, "urdfdom: " + messages.Joined());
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
