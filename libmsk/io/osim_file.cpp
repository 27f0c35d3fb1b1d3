#include "msk/io/osim_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "io/internal/muscle_property_tags.hpp"
#include "io/internal/osim_xml.hpp"
#include "io/internal/setup_xml.hpp"
#include "msk/model/joint_axes.hpp"

namespace msk {
namespace {

using tinyxml2::XMLElement;
using internal::OsimXml;

bool Is(const XMLElement* e, const char* tag) { return std::strcmp(e->Name(), tag) == 0; }

// Muscle curve objects (Millard2012EquilibriumMuscle's four, and the same names elsewhere).
bool IsCurveTag(const std::string& tag) { return tag.size() > 5 && tag.compare(tag.size() - 5, 5, "Curve") == 0; }

// OpenSim's quadrant names (WrapObject::extendFinalizeFromProperties): "all" (or unassigned),
// or an optional sign and one of x, y, z in either case; anything else is an error there too.
bool ParseQuadrant(const std::string& q, WrapQuadrant& out) {
  out = WrapQuadrant{};
  if (q.empty() || q == "all" || q == "ALL" || q == "All" || q == "Unassigned" || q == "unassigned") return true;
  size_t i = 0;
  int sign = 1;
  if (q[0] == '-' || q[0] == '+') {
    sign = q[0] == '-' ? -1 : 1;
    i = 1;
  }
  if (q.size() != i + 1) return false;
  const char c = q[i];
  const int axis = c == 'x' || c == 'X' ? 0 : c == 'y' || c == 'Y' ? 1 : c == 'z' || c == 'Z' ? 2 : -1;
  if (axis < 0) return false;
  out.axis = axis;
  out.sign = sign;
  return true;
}

// A frame a joint, marker or path point can attach to: a body plus a fixed offset.
struct FrameRef {
  int body = 0;
  Transform X_BF = Transform::Identity();
  Eigen::Vector3d xyz{0, 0, 0};  ///< the file's body-fixed x-y-z angles of X_BF's rotation
};

class OsimReader {
 public:
  OsimReader(const std::string& file) : x_(file) {}

  // Forces of a ForceSet document read against an existing model's bodies and coordinates.
  void AppendForces(Model& model, const tinyxml2::XMLDocument& doc) {
    WithModel(model, doc, "ForceSet", [&](const XMLElement* set) { ReadForces(set); });
  }

  // The markers of a MarkerSet document merged into an existing model the way OpenSim's
  // Model::updateMarkerSet does: a model marker of the same name is taken out, then the file's
  // markers are appended in file order.
  void UpdateMarkers(Model& model, const tinyxml2::XMLDocument& doc) {
    WithModel(model, doc, "MarkerSet", [&](const XMLElement* set) {
      std::vector<Marker> read;
      ReadMarkers(set, read);
      std::vector<Marker> merged;
      for (const Marker& m : model_.markers) {
        bool replaced = false;
        for (const Marker& r : read) replaced = replaced || r.name == m.name;
        if (!replaced) merged.push_back(m);
      }
      merged.insert(merged.end(), read.begin(), read.end());
      model_.markers = std::move(merged);
    });
  }

  Model Read(const tinyxml2::XMLDocument& doc) {
    const XMLElement* root = doc.RootElement();
    if (!root || !Is(root, "OpenSimDocument")) x_.Fail(root, "not an OpenSim model: the root element must be <OpenSimDocument>");
    const int version = root->IntAttribute("Version", 0);
    if (version < 20000)
      x_.Fail(root, "OpenSimDocument Version " + std::to_string(version) + " is too old; this reader takes OpenSim 2.x to 4.x files (20000 and up)");
    const XMLElement* m = x_.RequireChild(root, "Model");
    model_.name = m->Attribute("name") ? m->Attribute("name") : "";
    model_.source_file = x_.file();
    Body ground;
    ground.name = "ground";
    model_.bodies.push_back(ground);
    body_index_["ground"] = 0;

    // First pass: bodies (and their wrap objects) so that every later reference resolves.
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (Is(c, "BodySet")) ReadBodies(c);
    }
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (Is(c, "Ground")) {
        ReadWrapObjects(c, 0);
        if (const XMLElement* comps = c->FirstChildElement("components")) ReadOffsetFrames(comps, 0);
      }
    }
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement())
      if (Is(c, "JointSet")) ReadJoints(c);
    for (const auto& [e, child] : v3_joints_) ReadJoint(e, child);  // 3.x: joints inside their bodies
    OrderJoints(m);
    for (const XMLElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "Ground" || tag == "BodySet" || tag == "JointSet") continue;
      if (tag == "gravity") model_.gravity = x_.Vec3(c);
      else if (tag == "ConstraintSet") ReadConstraints(c);
      else if (tag == "ForceSet") ReadForces(c);
      else if (tag == "MarkerSet") ReadMarkers(c);
      else if (tag == "credits" || tag == "publications" || tag == "length_units" || tag == "force_units" ||
               tag == "assembly_accuracy" || tag == "defaults" || OsimXml::IsVisualOnly(tag.c_str()))
        continue;
      else if (tag == "ControllerSet" || tag == "ProbeSet" || tag == "ContactGeometrySet" || tag == "ComponentSet") {
        if (Objects(c) && Objects(c)->FirstChildElement())
          model_.warnings.push_back(x_.file() + ":" + std::to_string(c->GetLineNum()) + ": <" + tag + "> ignored (not used by the analyses)");
      } else {
        x_.Fail(c, "unsupported model element <" + tag + ">");
      }
    }
    ResolveMotionTypes();
    LimitForcesInSi();
    model_.Finalize();
    return std::move(model_);
  }

 private:
  const XMLElement* Objects(const XMLElement* set) const { return set->FirstChildElement("objects"); }

  // Reads the <set> of a document (<OpenSimDocument><set>…) against an existing model, whose
  // bodies and wrap objects the document's elements may name. The model is handed back whether
  // or not `read` throws (with what `read` changed: callers that need it whole work on a copy).
  template <class F>
  void WithModel(Model& model, const tinyxml2::XMLDocument& doc, const char* set_tag, F read) {
    const XMLElement* root = doc.RootElement();
    if (!root || !Is(root, "OpenSimDocument")) x_.Fail(root, "not an OpenSim document: the root element must be <OpenSimDocument>");
    const XMLElement* set = x_.RequireChild(root, set_tag);
    model_ = std::move(model);
    for (size_t b = 0; b < model_.bodies.size(); ++b) body_index_[model_.bodies[b].name] = static_cast<int>(b);
    for (size_t w = 0; w < model_.wrap_objects.size(); ++w) wrap_index_[model_.wrap_objects[w].name] = static_cast<int>(w);
    try {
      read(set);
    } catch (...) {
      model = std::move(model_);
      throw;
    }
    model = std::move(model_);
  }

  void ReadBodies(const XMLElement* set) {
    const XMLElement* objects = Objects(set);
    if (!objects) return;
    for (const XMLElement* b = objects->FirstChildElement(); b; b = b->NextSiblingElement()) {
      if (!Is(b, "Body")) x_.Fail(b, "unsupported body type <" + std::string(b->Name()) + ">");
      Body body;
      body.name = b->Attribute("name") ? b->Attribute("name") : "";
      body.source_line = b->GetLineNum();
      body.mass = x_.FiniteNumberOf(b, "mass", 0.0, 0.0, OsimXml::kMaxMagnitude);
      body.mass_center = x_.Vec3Of(b, "mass_center", Eigen::Vector3d::Zero());
      Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
      if (const XMLElement* in = b->FirstChildElement("inertia")) {
        const auto v = x_.Numbers(in);
        if (v.size() != 6) x_.Fail(in, "<inertia> must hold 6 numbers (Ixx Iyy Izz Ixy Ixz Iyz), found " + std::to_string(v.size()));
        for (double x : v)
          if (!(std::abs(x) <= OsimXml::kMaxMagnitude)) x_.Fail(in, "<inertia> holds " + std::to_string(x) + "; expected finite values within ±1e6");
        I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      } else {  // OpenSim 3 layout
        constexpr double M = OsimXml::kMaxMagnitude;
        const double xx = x_.FiniteNumberOf(b, "inertia_xx", 0, -M, M), yy = x_.FiniteNumberOf(b, "inertia_yy", 0, -M, M),
                     zz = x_.FiniteNumberOf(b, "inertia_zz", 0, -M, M);
        const double xy = x_.FiniteNumberOf(b, "inertia_xy", 0, -M, M), xz = x_.FiniteNumberOf(b, "inertia_xz", 0, -M, M),
                     yz = x_.FiniteNumberOf(b, "inertia_yz", 0, -M, M);
        I << xx, xy, xz, xy, yy, yz, xz, yz, zz;
      }
      body.inertia = I;
      // 3.x and earlier list ground as a body of the BodySet, with an empty <Joint/>.
      const bool ground = body.name == "ground" && b->FirstChildElement("Joint") && !b->FirstChildElement("Joint")->FirstChildElement();
      if (!ground) {
        if (body_index_.count(body.name)) x_.Fail(b, "duplicate body name '" + body.name + "'");
        body_index_[body.name] = static_cast<int>(model_.bodies.size());
        model_.bodies.push_back(body);
      }
      const int index = ground ? 0 : model_.num_bodies() - 1;
      for (const XMLElement* c = b->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string tag = c->Name();
        if (tag == "mass" || tag == "mass_center" || tag == "inertia" || tag.rfind("inertia_", 0) == 0 ||
            OsimXml::IsVisualOnly(c->Name()))
          continue;
        if (tag == "WrapObjectSet") ReadWrapObjects(b, index);
        else if (tag == "components") ReadOffsetFrames(c, index);
        else if (tag == "Joint") {  // 3.x: the joint to this body's parent
          const XMLElement* j = c->FirstChildElement();
          if (j && j->NextSiblingElement()) x_.Fail(j->NextSiblingElement(), "body '" + body.name + "' holds more than one joint");
          if (j) v3_joints_.emplace_back(j, index);
        } else {
          x_.Fail(c, "unsupported element <" + tag + "> in body '" + body.name + "'");
        }
      }
    }
  }

  void ReadWrapObjects(const XMLElement* owner, int body) {
    const XMLElement* set = owner->FirstChildElement("WrapObjectSet");
    if (!set || !Objects(set)) return;
    for (const XMLElement* w = Objects(set)->FirstChildElement(); w; w = w->NextSiblingElement()) {
      WrapObject o;
      o.name = w->Attribute("name") ? w->Attribute("name") : "";
      o.body = body;
      o.source_line = w->GetLineNum();
      if (Is(w, "WrapCylinder")) {
        o.shape = WrapShape::kCylinder;
        o.radius = x_.FiniteNumber(x_.RequireChild(w, "radius"), 1e-9, 100.0);
        o.length = x_.FiniteNumberOf(w, "length", 1.0, 0.0, 1000.0);
      } else if (Is(w, "WrapSphere")) {
        o.shape = WrapShape::kSphere;
        o.radius = x_.FiniteNumber(x_.RequireChild(w, "radius"), 1e-9, 100.0);
      } else if (Is(w, "WrapEllipsoid")) {
        o.shape = WrapShape::kEllipsoid;
        o.dimensions = x_.Vec3(x_.RequireChild(w, "dimensions"));
        if (!(o.dimensions.minCoeff() > 0)) x_.Fail(w, "WrapEllipsoid '" + o.name + "' needs positive <dimensions>");
      } else if (Is(w, "WrapTorus")) {
        o.shape = WrapShape::kTorus;
        o.inner_radius = x_.FiniteNumber(x_.RequireChild(w, "inner_radius"), 1e-9, 100.0);
        o.outer_radius = x_.FiniteNumber(x_.RequireChild(w, "outer_radius"), 1e-9, 100.0);
      } else {
        x_.Fail(w, "unsupported wrap object <" + std::string(w->Name()) + ">; supported: WrapCylinder, WrapSphere, WrapEllipsoid, WrapTorus");
      }
      o.active = x_.BoolOf(w, "active", true);
      const std::string quadrant = x_.TextOf(w, "quadrant", "all");
      if (!ParseQuadrant(quadrant, o.quadrant))
        x_.Fail(w, "wrap object '" + o.name + "': quadrant '" + quadrant + "' is not all, x, +x, -x, y, +y, -y, z, +z or -z");
      o.xyz_body_rotation = x_.Vec3Of(w, "xyz_body_rotation", Eigen::Vector3d::Zero());
      o.X_BW = internal::FromXyzBodyRotation(o.xyz_body_rotation,
                                             x_.Vec3Of(w, "translation", Eigen::Vector3d::Zero()));
      if (wrap_index_.count(o.name)) x_.Fail(w, "duplicate wrap object name '" + o.name + "'");
      wrap_index_[o.name] = static_cast<int>(model_.wrap_objects.size());
      model_.wrap_objects.push_back(o);
    }
  }

  // PhysicalOffsetFrames among a body's (or ground's) components: frames that joints, markers
  // and path points may name. Other components are not used by the analyses.
  void ReadOffsetFrames(const XMLElement* components, int owner) {
    for (const XMLElement* f = components->FirstChildElement(); f; f = f->NextSiblingElement()) {
      if (!Is(f, "PhysicalOffsetFrame")) {
        model_.warnings.push_back(x_.file() + ":" + std::to_string(f->GetLineNum()) + ": component <" + f->Name() + "> of body '" +
                                  model_.bodies[static_cast<size_t>(owner)].name + "' ignored (not used by the analyses)");
        continue;
      }
      const std::string parent = x_.TextOf(f, "socket_parent", "..");
      FrameRef r;
      r.body = parent == ".." ? owner : BodyByPath(f, parent);
      r.xyz = x_.Vec3Of(f, "orientation", Eigen::Vector3d::Zero());
      r.X_BF = internal::FromXyzBodyRotation(r.xyz, x_.Vec3Of(f, "translation", Eigen::Vector3d::Zero()));
      frames_[f->Attribute("name") ? f->Attribute("name") : ""] = r;
    }
  }

  // A PhysicalOffsetFrame a joint or a force owns, on a body.
  FrameRef OwnFrame(const XMLElement* f) const {
    if (!Is(f, "PhysicalOffsetFrame")) x_.Fail(f, "unsupported frame type <" + std::string(f->Name()) + ">");
    FrameRef r;
    r.body = BodyByPath(f, x_.TextOf(f, "socket_parent"));
    r.xyz = x_.Vec3Of(f, "orientation", Eigen::Vector3d::Zero());
    r.X_BF = internal::FromXyzBodyRotation(r.xyz, x_.Vec3Of(f, "translation", Eigen::Vector3d::Zero()));
    return r;
  }

  // A body or an offset frame of one, by socket path.
  FrameRef FrameByPath(const XMLElement* where, const std::string& path) const {
    const std::string name = internal::LastPathComponent(path);
    if (!body_index_.count(name))
      if (const auto it = frames_.find(name); it != frames_.end()) return it->second;
    FrameRef f;
    f.body = BodyByPath(where, path);
    return f;
  }

  // A body by socket path ("/bodyset/humerus", "/ground", "humerus").
  int BodyByPath(const XMLElement* where, const std::string& path) const {
    const std::string name = internal::LastPathComponent(path);
    const auto it = body_index_.find(name);
    if (it != body_index_.end()) return it->second;
    std::string names;
    for (const auto& b : model_.bodies) names += (names.empty() ? "" : ", ") + b.name;
    x_.Fail(where, "no body '" + path + "'; bodies are: " + names);
  }

  FrameRef ResolveFrame(const XMLElement* where, const std::string& path, const std::map<std::string, FrameRef>& local) const {
    const std::string name = internal::LastPathComponent(path);
    const auto it = local.find(name);
    if (it != local.end()) return it->second;
    return FrameByPath(where, path);
  }

  int CoordinateByPath(const XMLElement* where, const std::string& path) const {
    const std::string name = internal::LastPathComponent(path);
    const int i = model_.FindCoordinate(name);
    if (i >= 0) return i;
    std::string names;
    for (const auto& c : model_.coordinates) names += (names.empty() ? "" : ", ") + c.name;
    x_.Fail(where, "no coordinate '" + path + "'; coordinates are: " + names);
  }

  void ReadCoordinates(const XMLElement* joint_e, int joint_index, Joint& joint) {
    const XMLElement* coords = joint_e->FirstChildElement("coordinates");
    if (!coords)
      if (const XMLElement* set = joint_e->FirstChildElement("CoordinateSet")) coords = Objects(set);  // 3.x
    if (!coords) return;
    for (const XMLElement* c = coords->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (!Is(c, "Coordinate")) x_.Fail(c, "unexpected <" + std::string(c->Name()) + "> in <coordinates>");
      Coordinate q;
      q.name = c->Attribute("name") ? c->Attribute("name") : "";
      if (model_.FindCoordinate(q.name) >= 0) x_.Fail(c, "duplicate coordinate name '" + q.name + "'");
      q.joint = joint_index;
      q.default_value = x_.FiniteNumberOf(c, "default_value", 0.0, -OsimXml::kMaxMagnitude, OsimXml::kMaxMagnitude);
      if (const XMLElement* r = c->FirstChildElement("range")) {
        const auto v = x_.Numbers(r);
        if (v.size() != 2) x_.Fail(r, "<range> must hold 2 numbers");
        if (!(std::abs(v[0]) <= OsimXml::kMaxMagnitude && std::abs(v[1]) <= OsimXml::kMaxMagnitude))
          x_.Fail(r, "<range> of coordinate '" + q.name + "' must be finite");
        q.range_min = v[0];
        q.range_max = v[1];
      }
      q.locked = x_.BoolOf(c, "locked", false);
      q.clamped = x_.BoolOf(c, "clamped", false);
      q.prescribed = x_.BoolOf(c, "prescribed", false);
      if (q.prescribed) x_.Fail(c, "coordinate '" + q.name + "' is prescribed by a function of time; prescribed coordinates are not supported");
      joint.coordinates.push_back(model_.num_coordinates());
      model_.coordinates.push_back(q);
    }
  }

  // The other joint types are CustomJoints with unit axes (model/joint_axes.hpp).
  void StandardAxes(const XMLElement* e, Joint& j) {
    try {
      j.axes = StandardJointAxes(j.type, j.coordinates);
    } catch (const std::invalid_argument& err) {
      x_.Fail(e, OsimXml::Describe(e) + ": " + err.what());
    }
  }

  void ReadSpatialTransform(const XMLElement* joint_e, Joint& j) {
    const XMLElement* st = x_.RequireChild(joint_e, "SpatialTransform");
    static const char* kNames[6] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};
    int k = 0;
    for (const XMLElement* a = st->FirstChildElement(); a; a = a->NextSiblingElement(), ++k) {
      if (!Is(a, "TransformAxis") || k >= 6) x_.Fail(a, "a <SpatialTransform> holds exactly six <TransformAxis>");
      const char* name = a->Attribute("name");
      if (!name || std::strcmp(name, kNames[k]) != 0)
        x_.Fail(a, std::string("TransformAxis ") + std::to_string(k + 1) + " must be named '" + kNames[k] + "'");
      TransformAxis axis;
      axis.file_axis = x_.Vec3(x_.RequireChild(a, "axis"));
      if (axis.file_axis.norm() == 0) x_.Fail(a, "TransformAxis '" + std::string(name) + "' has a zero axis");
      axis.axis = axis.file_axis.normalized();
      const std::string coord_text = x_.TextOf(a, "coordinates");
      std::istringstream words(coord_text);
      std::vector<std::string> names;
      for (std::string w; words >> w;) names.push_back(w);
      if (names.size() > 1)
        x_.Fail(a, "TransformAxis '" + std::string(name) + "' depends on " + std::to_string(names.size()) +
                       " coordinates; functions of several coordinates are not supported");
      if (!names.empty()) axis.coordinate = CoordinateByPath(a, names[0]);
      // Every child other than <coordinates> and <axis> is the axis' function; ParseFunction
      // rejects anything that is not a known function type.
      const XMLElement* f = nullptr;
      for (const XMLElement* c = a->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (Is(c, "coordinates") || Is(c, "axis")) continue;
        if (f) x_.Fail(c, "TransformAxis '" + std::string(name) + "' holds more than one function");
        f = c;
      }
      if (f && Is(f, "function")) axis.function = x_.FunctionIn(f);  // 2.x/3.x: the function inside <function>
      else if (f) axis.function = x_.ParseFunction(f);
      else if (axis.coordinate >= 0) axis.function = Function::Linear(1.0, 0.0);
      j.axes[k] = axis;
    }
    if (k != 6) x_.Fail(st, "a <SpatialTransform> holds exactly six <TransformAxis>, found " + std::to_string(k));
    j.name = joint_e->Attribute("name") ? joint_e->Attribute("name") : j.name;
    try {
      (void)IndependentJointAxes(j);  // Simbody would abort on such a joint
    } catch (const std::invalid_argument& e) {
      x_.Fail(st, e.what());
    }
  }

  void ReadJoints(const XMLElement* set) {
    const XMLElement* objects = Objects(set);
    if (!objects) return;
    for (const XMLElement* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) ReadJoint(e, -1);
  }

  // One joint element. 4.x (JointSet): frames by socket paths. 3.x and earlier (the joint
  // inside its child body's <Joint>, `child_body` >= 0): <parent_body>, the joint frame in the
  // parent as location_in_parent/orientation_in_parent and in the child as
  // location/orientation, coordinates in a <CoordinateSet>.
  void ReadJoint(const XMLElement* e, int child_body) {
    Joint j;
    j.name = e->Attribute("name") ? e->Attribute("name") : "";
    j.source_line = e->GetLineNum();
    const std::string tag = e->Name();
    static const std::map<std::string, JointType> kTypes = {
        {"CustomJoint", JointType::kCustom},       {"WeldJoint", JointType::kWeld},   {"PinJoint", JointType::kPin},
        {"SliderJoint", JointType::kSlider},       {"UniversalJoint", JointType::kUniversal},
        {"GimbalJoint", JointType::kGimbal},       {"BallJoint", JointType::kBall},   {"FreeJoint", JointType::kFree},
        {"PlanarJoint", JointType::kPlanar}};
    const auto type = kTypes.find(tag);
    if (type == kTypes.end())
      x_.Fail(e, "unsupported joint type <" + tag +
                     ">; supported: CustomJoint, WeldJoint, PinJoint, SliderJoint, UniversalJoint, GimbalJoint, BallJoint, FreeJoint, PlanarJoint");
    j.type = type->second;
    const int index = static_cast<int>(model_.joints.size());
    ReadCoordinates(e, index, j);
    const bool v3 = child_body >= 0;
    if (v3) {
      const XMLElement* parent = x_.RequireChild(e, "parent_body");
      j.parent_body = BodyByPath(parent, x_.Text(parent));
      j.orientation_in_parent = x_.Vec3Of(e, "orientation_in_parent", Eigen::Vector3d::Zero());
      j.X_PF = internal::FromXyzBodyRotation(j.orientation_in_parent, x_.Vec3Of(e, "location_in_parent", Eigen::Vector3d::Zero()));
      j.child_body = child_body;
      j.orientation_in_child = x_.Vec3Of(e, "orientation", Eigen::Vector3d::Zero());
      j.X_BM = internal::FromXyzBodyRotation(j.orientation_in_child, x_.Vec3Of(e, "location", Eigen::Vector3d::Zero()));
    } else {
      std::map<std::string, FrameRef> frames;
      if (const XMLElement* fs = e->FirstChildElement("frames"))
        for (const XMLElement* f = fs->FirstChildElement(); f; f = f->NextSiblingElement()) frames[f->Attribute("name") ? f->Attribute("name") : ""] = OwnFrame(f);
      const XMLElement* parent = x_.RequireChild(e, "socket_parent_frame");
      const XMLElement* child = x_.RequireChild(e, "socket_child_frame");
      const FrameRef pf = ResolveFrame(parent, x_.Text(parent), frames);
      const FrameRef cf = ResolveFrame(child, x_.Text(child), frames);
      j.parent_body = pf.body;
      j.X_PF = pf.X_BF;
      j.orientation_in_parent = pf.xyz;
      j.child_body = cf.body;
      j.X_BM = cf.X_BF;
      j.orientation_in_child = cf.xyz;
      if (j.child_body == 0) x_.Fail(child, "joint '" + j.name + "' has ground as its child");
    }
    if (j.type == JointType::kCustom) ReadSpatialTransform(e, j);
    else StandardAxes(e, j);
    static const char* kKnown[] = {"socket_parent_frame", "socket_child_frame", "coordinates", "frames", "SpatialTransform", "reverse",
                                   "parent_body", "location_in_parent", "orientation_in_parent", "location", "orientation", "CoordinateSet"};
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string t = c->Name();
      if (std::find(std::begin(kKnown), std::end(kKnown), t) != std::end(kKnown) || OsimXml::IsVisualOnly(c->Name())) continue;
      x_.Fail(c, "unsupported element <" + t + "> in joint '" + j.name + "'");
    }
    if (x_.BoolOf(e, "reverse", false)) x_.Fail(e, "joint '" + j.name + "' is reversed; reversed joints are not supported");
    joint_lines_.push_back(e);
    model_.joints.push_back(j);
  }

  // Joints in parent-before-child order; every body but ground must have exactly one joint.
  void OrderJoints(const XMLElement* model_e) {
    std::vector<int> joint_of_child(model_.bodies.size(), -1);
    for (size_t i = 0; i < model_.joints.size(); ++i) {
      const int child = model_.joints[i].child_body;
      if (joint_of_child[child] >= 0)
        x_.Fail(joint_lines_[i], "body '" + model_.bodies[child].name + "' is the child of two joints ('" +
                                     model_.joints[joint_of_child[child]].name + "' and '" + model_.joints[i].name +
                                     "'); closed loops are not supported");
      joint_of_child[child] = static_cast<int>(i);
    }
    for (size_t b = 1; b < model_.bodies.size(); ++b)
      if (joint_of_child[b] < 0)
        throw ParseError(x_.file(), model_.bodies[b].source_line, 0,
                         "body '" + model_.bodies[b].name + "' is not the child of any joint");
    std::vector<int> order;
    std::vector<char> placed(model_.bodies.size(), 0);
    placed[0] = 1;
    while (order.size() < model_.joints.size()) {
      bool progress = false;
      for (size_t i = 0; i < model_.joints.size(); ++i) {
        const Joint& j = model_.joints[i];
        if (!placed[j.child_body] && placed[j.parent_body]) {
          placed[j.child_body] = 1;
          order.push_back(static_cast<int>(i));
          progress = true;
        }
      }
      if (!progress) x_.Fail(model_e, "the joints do not form a tree rooted at ground");
    }
    // Re-index joints (and the coordinates' joint field); coordinates keep file order.
    std::vector<Joint> sorted;
    std::vector<int> new_index(model_.joints.size());
    for (size_t k = 0; k < order.size(); ++k) {
      new_index[order[k]] = static_cast<int>(k);
      sorted.push_back(model_.joints[order[k]]);
    }
    for (auto& q : model_.coordinates) q.joint = new_index[q.joint];
    model_.joints = std::move(sorted);
  }

  // OpenSim 4's rule (CustomJoint::constructCoordinates), axis by axis in order: an axis the
  // coordinate drives through a LinearFunction of slope ±1 makes it Rotational (axes 1–3) or
  // Translational (axes 4–6), the later such axis winning; any other function makes it
  // Coupled unless an axis has already made it Rotational or Translational. So the knee of
  // gait models (a rotation plus spline translations) is Rotational, MoBL-ARMS' wrist
  // (splines only) Coupled. The other joint types are CustomJoints with unit axes here. OpenSim
  // neither converts Coupled coordinates from degrees when reading inDegrees=yes files nor
  // when writing them, and names their generalized forces `_force`.
  void ResolveMotionTypes() {
    for (size_t i = 0; i < model_.coordinates.size(); ++i) {
      Coordinate& q = model_.coordinates[i];
      const Joint& j = model_.joints[q.joint];
      enum { kUndefined, kRot, kTrans, kCoupled } mt = kUndefined;
      for (int k = 0; k < 6; ++k) {
        if (j.axes[k].coordinate != static_cast<int>(i)) continue;
        if (j.axes[k].function.IsUnitSlopeLinear()) mt = k < 3 ? kRot : kTrans;
        else if (mt == kUndefined) mt = kCoupled;
      }
      q.motion_type = mt == kRot ? MotionType::kRotational : mt == kTrans ? MotionType::kTranslational : MotionType::kCoupled;
    }
  }

  void ReadConstraints(const XMLElement* set) {
    const XMLElement* objects = Objects(set);
    if (!objects) return;
    for (const XMLElement* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (!Is(e, "CoordinateCouplerConstraint"))
        x_.Fail(e, "unsupported constraint <" + std::string(e->Name()) + ">; supported: CoordinateCouplerConstraint");
      const bool enforced = x_.BoolOf(e, "isEnforced", x_.BoolOf(e, "isDisabled", false) ? false : true);
      if (!enforced) continue;
      CouplerConstraint c;
      c.name = e->Attribute("name") ? e->Attribute("name") : "";
      c.source_line = e->GetLineNum();
      const std::string independents = x_.TextOf(e, "independent_coordinate_names");
      std::istringstream words(independents);
      std::vector<std::string> names;
      for (std::string w; words >> w;) names.push_back(w);
      if (names.size() != 1)
        x_.Fail(e, "coupler '" + c.name + "' has " + std::to_string(names.size()) +
                       " independent coordinates; couplers of one independent coordinate are supported");
      c.independent = CoordinateByPath(e, names[0]);
      c.dependent = CoordinateByPath(e, x_.TextOf(e, "dependent_coordinate_name"));
      c.function = x_.FunctionIn(x_.RequireChild(e, "coupled_coordinates_function"));
      c.scale_factor = x_.NumberOf(e, "scale_factor", 1.0);
      if (model_.coordinates[c.dependent].coupler >= 0)
        x_.Fail(e, "coordinate '" + model_.coordinates[c.dependent].name + "' is the dependent of two couplers");
      model_.coordinates[c.dependent].coupler = static_cast<int>(model_.couplers.size());
      model_.couplers.push_back(c);
    }
  }

  void ReadMarkers(const XMLElement* set, std::vector<Marker>& into) {
    const XMLElement* objects = Objects(set);
    if (!objects) return;
    for (const XMLElement* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (!Is(e, "Marker")) x_.Fail(e, "unsupported marker type <" + std::string(e->Name()) + ">");
      Marker mk;
      mk.name = e->Attribute("name") ? e->Attribute("name") : "";
      const XMLElement* frame = e->FirstChildElement("socket_parent_frame");
      if (!frame) frame = e->FirstChildElement("body");  // 3.x
      if (!frame) x_.Fail(e, "marker '" + mk.name + "' names no <socket_parent_frame> (or 3.x <body>)");
      const FrameRef f = FrameByPath(frame, x_.Text(frame));
      mk.body = f.body;
      mk.location = f.X_BF * x_.Vec3Of(e, "location", Eigen::Vector3d::Zero());
      mk.fixed = x_.BoolOf(e, "fixed", false);
      for (const Marker& other : into)
        if (other.name == mk.name) x_.Fail(e, "duplicate marker name '" + mk.name + "'");
      into.push_back(mk);
    }
  }
  void ReadMarkers(const XMLElement* set) { ReadMarkers(set, model_.markers); }

  PathDescription ReadPath(const XMLElement* gp) {
    PathDescription path;
    if (const XMLElement* pps = gp->FirstChildElement("PathPointSet")) {
      const XMLElement* objects = Objects(pps);
      for (const XMLElement* p = objects ? objects->FirstChildElement() : nullptr; p; p = p->NextSiblingElement()) {
        PathPoint pt;
        pt.name = p->Attribute("name") ? p->Attribute("name") : "";
        const XMLElement* frame = p->FirstChildElement("socket_parent_frame");
        if (!frame) frame = p->FirstChildElement("body");  // 3.x
        if (!frame) x_.Fail(p, "path point '" + pt.name + "' names no <socket_parent_frame> (or 3.x <body>)");
        const FrameRef f = FrameByPath(frame, x_.Text(frame));
        pt.body = f.body;
        // 3.x names a point's coordinate directly, 4.x by socket.
        auto coordinate_of = [&](const char* socket, const char* v3) {
          const XMLElement* c = p->FirstChildElement(socket);
          if (!c) c = p->FirstChildElement(v3);
          if (!c) x_.Fail(p, "path point '" + pt.name + "' names no <" + socket + ">");
          return CoordinateByPath(c, x_.Text(c));
        };
        if (Is(p, "PathPoint")) {
          pt.type = PathPointType::kFixed;
          pt.location = f.X_BF * x_.Vec3(x_.RequireChild(p, "location"));
        } else if (Is(p, "ConditionalPathPoint")) {
          pt.type = PathPointType::kConditional;
          pt.location = f.X_BF * x_.Vec3(x_.RequireChild(p, "location"));
          pt.coordinate = coordinate_of("socket_coordinate", "coordinate");
          const auto r = x_.Numbers(x_.RequireChild(p, "range"));
          if (r.size() != 2) x_.Fail(p, "<range> of a ConditionalPathPoint must hold 2 numbers");
          pt.range_min = r[0];
          pt.range_max = r[1];
        } else if (Is(p, "MovingPathPoint")) {
          pt.type = PathPointType::kMoving;
          static const char* kLoc[3] = {"x_location", "y_location", "z_location"};
          static const char* kCoord[3] = {"socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"};
          static const char* kCoord3[3] = {"x_coordinate", "y_coordinate", "z_coordinate"};
          if (!f.X_BF.isApprox(Transform::Identity()))
            x_.Fail(p, "MovingPathPoint '" + pt.name + "' on an offset frame: not supported (only on a body)");
          for (int k = 0; k < 3; ++k) {
            pt.location_functions[k] = x_.FunctionIn(x_.RequireChild(p, kLoc[k]));
            pt.location_coordinates[k] = coordinate_of(kCoord[k], kCoord3[k]);
          }
        } else {
          x_.Fail(p, "unsupported path point <" + std::string(p->Name()) + ">; supported: PathPoint, ConditionalPathPoint, MovingPathPoint");
        }
        path.points.push_back(pt);
      }
    }
    if (const XMLElement* pws = gp->FirstChildElement("PathWrapSet")) {
      const XMLElement* objects = Objects(pws);
      for (const XMLElement* w = objects ? objects->FirstChildElement() : nullptr; w; w = w->NextSiblingElement()) {
        if (!Is(w, "PathWrap")) x_.Fail(w, "unsupported element <" + std::string(w->Name()) + "> in <PathWrapSet>");
        PathWrap pw;
        const std::string name = x_.TextOf(w, "wrap_object");
        const auto it = wrap_index_.find(name);
        if (it == wrap_index_.end()) x_.Fail(w, "no wrap object '" + name + "' in the model");
        pw.wrap_object = it->second;
        pw.method = x_.TextOf(w, "method", "hybrid");
        if (pw.method != "hybrid" && pw.method != "midpoint" && pw.method != "axial")
          x_.Fail(w, "unknown wrap method '" + pw.method + "'; expected hybrid, midpoint or axial");
        if (const XMLElement* r = w->FirstChildElement("range")) {
          const auto v = x_.Numbers(r);
          if (v.size() != 2) x_.Fail(r, "<range> of a PathWrap must hold 2 numbers");
          pw.range_begin = static_cast<int>(v[0]);
          pw.range_end = static_cast<int>(v[1]);
        }
        path.wraps.push_back(pw);
      }
    }
    return path;
  }

  // Scalar children as numbers (or text when not numeric), function children, curve objects.
  void ReadProperties(const XMLElement* e, std::map<std::string, double>& numbers, std::map<std::string, std::string>* text,
                      std::map<std::string, Function>* functions,
                      std::map<std::string, std::map<std::string, double>>* curves) {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "GeometryPath" || OsimXml::IsVisualOnly(c->Name())) continue;
      if (OsimXml::IsFunction(c->Name())) {
        if (!functions) x_.Fail(c, "unexpected function <" + tag + "> in " + OsimXml::Describe(e));
        (*functions)[tag] = x_.ParseFunction(c);
        continue;
      }
      // A function-valued property: <active_force_length_curve><SimmSpline …/></…>.
      if (const XMLElement* only = c->FirstChildElement();
          functions && only && !only->NextSiblingElement() && OsimXml::IsFunction(only->Name())) {
        (*functions)[tag] = x_.ParseFunction(only);
        continue;
      }
      // A force's own offset frames (BushingForce: read by the caller) and sub-components.
      if (!curves && (tag == "frames" || tag == "components")) continue;
      // An object property (a curve): its own properties, possibly none at all ("All
      // properties of this object have their default values"), which an object element with a
      // name attribute tells apart from an unset scalar property.
      if (c->FirstChildElement() || (curves && c->Attribute("name") && IsCurveTag(tag))) {
        if (!curves) x_.Fail(c, "unsupported element <" + tag + "> in " + OsimXml::Describe(e));
        auto& props = (*curves)[tag];
        for (const XMLElement* p = c->FirstChildElement(); p; p = p->NextSiblingElement()) {
          if (p->FirstChildElement()) x_.Fail(p, "unsupported nested element <" + std::string(p->Name()) + "> in <" + tag + ">");
          if (x_.IsEmpty(p)) continue;  // an optional property left unset: the curve computes it
          const std::string t = x_.Text(p);
          if (t == "true" || t == "false") props[p->Name()] = t == "true" ? 1.0 : 0.0;
          else props[p->Name()] = x_.Number(p);
        }
        continue;
      }
      if (x_.IsEmpty(c)) continue;  // an optional property left unset takes its default
      const std::string t = x_.Text(c);
      // A flag is kept as its text where the element keeps text, so that it is written back as a flag.
      if ((t == "true" || t == "false") && !text) {
        numbers[tag] = t == "true" ? 1.0 : 0.0;
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (!t.empty() && end == t.c_str() + t.size()) numbers[tag] = v;
      else if (text) (*text)[tag] = t;
      else x_.Fail(c, "<" + tag + "> holds '" + t + "'; expected a number");
    }
  }

  // The muscle classes and how each names its pennation property.
  static bool MuscleModelOf(const std::string& tag, MuscleModel& model) {
    static const std::map<std::string, MuscleModel> kModels = {
        {"Millard2012EquilibriumMuscle", MuscleModel::kMillard2012Equilibrium},
        {"Thelen2003Muscle", MuscleModel::kThelen2003},
        {"RigidTendonMuscle", MuscleModel::kRigidTendon},
        {"DeGrooteFregly2016Muscle", MuscleModel::kDeGrooteFregly2016},
        {"Schutte1993Muscle_Deprecated", MuscleModel::kSchutte1993},
        {"Delp1990Muscle_Deprecated", MuscleModel::kDelp1990},
        {"Schutte1993Muscle", MuscleModel::kSchutte1993},  // their names before OpenSim 4
        {"Delp1990Muscle", MuscleModel::kDelp1990},
        {"Thelen2003Muscle_Deprecated", MuscleModel::kThelen2003}};
    const auto it = kModels.find(tag);
    if (it == kModels.end()) return false;
    model = it->second;
    return true;
  }

  void ReadMuscle(const XMLElement* e, MuscleModel model) {
    Muscle mu;
    mu.name = e->Attribute("name") ? e->Attribute("name") : "";
    mu.model = model;
    mu.source_line = e->GetLineNum();
    mu.path = ReadPath(x_.RequireChild(e, "GeometryPath"));
    ReadProperties(e, mu.properties, &mu.text, &mu.functions, &mu.curves);
    auto take = [&](const char* key, double& out) {
      const auto it = mu.properties.find(key);
      if (it != mu.properties.end()) {
        out = it->second;
        mu.properties.erase(it);
      }
    };
    take("max_isometric_force", mu.max_isometric_force);
    take("optimal_fiber_length", mu.optimal_fiber_length);
    take("tendon_slack_length", mu.tendon_slack_length);
    take("pennation_angle_at_optimal", mu.pennation_angle_at_optimal);
    take("pennation_angle", mu.pennation_angle_at_optimal);  // the deprecated muscles' name for it
    take("max_contraction_velocity", mu.max_contraction_velocity);
    internal::TakeProperties(mu.properties, mu.settings);
    internal::ForEachMillardCurve(mu.millard_curves, [&](const char* curve, auto& set) {
      internal::TakeCurve(mu, curve, set);
      if (const auto left = mu.curves.find(curve); left != mu.curves.end())
        for (const auto& [property, value] : left->second)
          model_.warnings.push_back(x_.file() + ":" + std::to_string(mu.source_line) + ": muscle '" + mu.name + "': " + curve + " property '" +
                                    property + "' is not one OpenSim's curve has; kept in the model, not used");
    });
    mu.ignore_tendon_compliance = TakeFlag(mu.text, "ignore_tendon_compliance", mu.ignore_tendon_compliance);
    mu.applies_force = AppliesForce(mu.text);
    // The numbers every force law divides by or scales with: physical, or the file is corrupt
    // (a force of 1e308 N makes every solver crawl; a zero length divides by zero).
    auto check = [&](double v, const char* what, double lo, double hi) {
      if (!(v >= lo && v <= hi))
        x_.Fail(e, "muscle '" + mu.name + "': " + what + " is " + std::to_string(v) + "; expected a value in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    };
    check(mu.max_isometric_force, "max_isometric_force (N)", 0.0, 1e6);
    check(mu.optimal_fiber_length, "optimal_fiber_length (m)", 1e-6, 10.0);
    check(mu.tendon_slack_length, "tendon_slack_length (m)", 0.0, 10.0);
    check(mu.pennation_angle_at_optimal, "pennation_angle_at_optimal (rad)", 0.0, 1.5707);
    check(mu.max_contraction_velocity, "max_contraction_velocity (optimal lengths/s)", 1e-6, 1e3);
    if (model_.FindMuscle(mu.name) >= 0) x_.Fail(e, "duplicate muscle name '" + mu.name + "'");
    model_.muscles.push_back(std::move(mu));
  }

  // A flag property ("true"/"false" among the text properties) taken out of them.
  static bool TakeFlag(std::map<std::string, std::string>& text, const char* key, bool fallback) {
    const auto it = text.find(key);
    if (it == text.end() || (it->second != "true" && it->second != "false")) return fallback;
    const bool v = it->second == "true";
    text.erase(it);
    return v;
  }

  // appliesForce (4.x) or isDisabled (3.x), taken out of the text properties.
  static bool AppliesForce(std::map<std::string, std::string>& text) {
    const bool on = TakeFlag(text, "appliesForce", true);
    return !TakeFlag(text, "isDisabled", false) && on;
  }

  void ReadActuator(const XMLElement* e, ActuatorType type) {
    Actuator a;
    a.name = e->Attribute("name") ? e->Attribute("name") : "";
    a.type = type;
    a.source_line = e->GetLineNum();
    a.optimal_force = x_.NumberOf(e, "optimal_force", 1.0);
    a.min_control = x_.NumberOf(e, "min_control", a.min_control);
    a.max_control = x_.NumberOf(e, "max_control", a.max_control);
    a.applies_force = x_.BoolOf(e, "appliesForce", true) && !x_.BoolOf(e, "isDisabled", false);
    if (!(a.min_control <= a.max_control)) x_.Fail(e, OsimXml::Describe(e) + ": min_control exceeds max_control");
    if (!std::isfinite(a.optimal_force)) x_.Fail(e, OsimXml::Describe(e) + ": optimal_force must be finite");
    // An actuator names its body or coordinate by name (3.x and 4.x alike) or by socket path.
    auto named = [&](const char* tag, const char* socket) -> const XMLElement* {
      if (const XMLElement* c = e->FirstChildElement(tag)) return c;
      if (const XMLElement* c = e->FirstChildElement(socket)) return c;
      x_.Fail(e, OsimXml::Describe(e) + " needs <" + tag + ">");
    };
    switch (type) {
      case ActuatorType::kCoordinate: {
        const XMLElement* c = named("coordinate", "socket_coordinate");
        a.coordinate = CoordinateByPath(c, x_.Text(c));
        break;
      }
      case ActuatorType::kPoint: {
        const XMLElement* b = named("body", "socket_body");
        a.body = BodyByPath(b, x_.Text(b));
        a.point = x_.Vec3Of(e, "point", Eigen::Vector3d::Zero());
        a.point_is_global = x_.BoolOf(e, "point_is_global", false);
        a.direction = x_.Vec3Of(e, "direction", Eigen::Vector3d::UnitX());
        a.force_is_global = x_.BoolOf(e, "force_is_global", false);
        if (!(a.direction.norm() > 0)) x_.Fail(e, OsimXml::Describe(e) + ": <direction> must be a non-zero vector");
        a.direction.normalize();  // OpenSim applies the unit direction
        break;
      }
      case ActuatorType::kTorque: {
        const XMLElement* ba = named("bodyA", "socket_bodyA");
        const XMLElement* bb = named("bodyB", "socket_bodyB");
        a.body_a = BodyByPath(ba, x_.Text(ba));
        a.body_b = BodyByPath(bb, x_.Text(bb));
        a.axis = x_.Vec3Of(e, "axis", Eigen::Vector3d::UnitZ());
        a.torque_is_global = x_.BoolOf(e, "torque_is_global", true);
        if (!(a.axis.norm() > 0)) x_.Fail(e, OsimXml::Describe(e) + ": <axis> must be a non-zero vector");
        a.axis.normalize();
        break;
      }
      case ActuatorType::kPath: a.path = ReadPath(x_.RequireChild(e, "GeometryPath")); break;
    }
    for (const auto& other : model_.actuators)
      if (other.name == a.name) x_.Fail(e, "duplicate actuator name '" + a.name + "'");
    model_.actuators.push_back(std::move(a));
  }

  // A CoordinateLimitForce as the file gives it, OpenSim's defaults where it sets none; in SI
  // once the motion types are known (LimitForcesInSi).
  CoordinateLimitForce LimitForce(const XMLElement* e, const OtherForce& read) {
    CoordinateLimitForce c;
    c.name = read.name;
    c.source_line = read.source_line;
    c.applies_force = read.applies_force;
    const auto coordinate = read.text.find("coordinate");
    if (coordinate == read.text.end()) x_.Fail(e, "CoordinateLimitForce '" + read.name + "' names no <coordinate>");
    c.coordinate = CoordinateByPath(e, coordinate->second);
    auto get = [&](const char* key, double fallback) {
      const auto it = read.properties.find(key);
      return it == read.properties.end() ? fallback : it->second;
    };
    c.q_upper = get("upper_limit", 0.0);
    c.q_lower = get("lower_limit", 0.0);
    c.k_upper = get("upper_stiffness", 1.0);
    c.k_lower = get("lower_stiffness", 1.0);
    c.damping = get("damping", 0.001);
    c.transition = get("transition", 0.1);
    return c;
  }

  // For a rotational coordinate a CoordinateLimitForce's limits, transition, stiffness and
  // damping are per degree in the file (w = π/180); for any other (translational, coupled) SI.
  void LimitForcesInSi() {
    for (CoordinateLimitForce& c : model_.coordinate_limit_forces) {
      const double w = model_.coordinates[static_cast<size_t>(c.coordinate)].motion_type == MotionType::kRotational ? M_PI / 180 : 1.0;
      c.q_upper *= w;
      c.q_lower *= w;
      c.k_upper /= w;
      c.k_lower /= w;
      c.damping /= w;
      c.transition *= w;
    }
  }

  void ReadForces(const XMLElement* set) {
    const XMLElement* objects = Objects(set);
    if (!objects) return;
    static const std::map<std::string, ActuatorType> kActuators = {{"CoordinateActuator", ActuatorType::kCoordinate},
                                                                   {"PointActuator", ActuatorType::kPoint},
                                                                   {"TorqueActuator", ActuatorType::kTorque},
                                                                   {"PathActuator", ActuatorType::kPath}};
    // Forces kept with their properties: CoordinateLimitForce is applied by ID; the others
    // are named by the tools that do not apply them.
    static const char* kPassive[] = {"Ligament", "CoordinateLimitForce", "PathSpring", "PointToPointSpring", "BushingForce"};
    // Contact forces act only between contact geometry, which these analyses do not use.
    static const char* kContact[] = {"HuntCrossleyForce", "ElasticFoundationForce", "SmoothSphereHalfSpaceForce"};
    for (const XMLElement* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      const std::string name = e->Attribute("name") ? e->Attribute("name") : "";
      MuscleModel muscle_model;
      if (MuscleModelOf(tag, muscle_model)) {
        ReadMuscle(e, muscle_model);
        continue;
      }
      if (const auto it = kActuators.find(tag); it != kActuators.end()) {
        ReadActuator(e, it->second);
        continue;
      }
      if (std::find(std::begin(kContact), std::end(kContact), tag) != std::end(kContact)) {
        model_.warnings.push_back(x_.file() + ":" + std::to_string(e->GetLineNum()) + ": <" + tag + "> '" + name +
                                  "' skipped (contact forces are not used by IK, ID or SO)");
        continue;
      }
      if (std::find(std::begin(kPassive), std::end(kPassive), tag) == std::end(kPassive))
        x_.Fail(e, "unsupported force <" + tag +
                       ">; supported: Millard2012EquilibriumMuscle, Thelen2003Muscle, RigidTendonMuscle, DeGrooteFregly2016Muscle, "
                       "Schutte1993Muscle_Deprecated, Delp1990Muscle_Deprecated, CoordinateActuator, PointActuator, "
                       "TorqueActuator, PathActuator, Ligament, CoordinateLimitForce, PathSpring, PointToPointSpring, "
                       "BushingForce (contact forces are skipped)");
      OtherForce f;
      f.name = name;
      f.source_line = e->GetLineNum();
      if (const XMLElement* gp = e->FirstChildElement("GeometryPath")) f.path = ReadPath(gp);
      if (const XMLElement* fs = e->FirstChildElement("frames"))
        for (const XMLElement* fe = fs->FirstChildElement(); fe; fe = fe->NextSiblingElement()) {
          const FrameRef r = OwnFrame(fe);
          f.frames.push_back({fe->Attribute("name") ? fe->Attribute("name") : "", r.body, r.X_BF, r.xyz});
        }
      ReadProperties(e, f.properties, &f.text, &f.functions, nullptr);
      f.applies_force = AppliesForce(f.text);
      if (tag == "CoordinateLimitForce") {
        model_.coordinate_limit_forces.push_back(LimitForce(e, f));
        continue;
      }
      f.type = tag == "Ligament"       ? PassiveForceType::kLigament
               : tag == "PathSpring"   ? PassiveForceType::kPathSpring
               : tag == "BushingForce" ? PassiveForceType::kBushingForce
                                       : PassiveForceType::kPointToPointSpring;
      if (f.type == PassiveForceType::kLigament || f.type == PassiveForceType::kPathSpring) {
        const auto rest = f.properties.find("resting_length");
        if (rest != f.properties.end()) {
          f.resting_length = rest->second;
          f.properties.erase(rest);
        }
      }
      model_.other_forces.push_back(std::move(f));
    }
  }

  OsimXml x_;
  Model model_;
  std::map<std::string, int> body_index_;
  std::map<std::string, int> wrap_index_;
  std::vector<const XMLElement*> joint_lines_;
  std::map<std::string, FrameRef> frames_;                      // offset frames among components
  std::vector<std::pair<const XMLElement*, int>> v3_joints_;  // 3.x: joint element, child body
};

Model ParseDocument(const std::string& name, const tinyxml2::XMLDocument& doc) {
  if (doc.Error())
    throw ParseError(name, doc.ErrorLineNum(), 0, std::string("malformed XML: ") + doc.ErrorStr());
  Model model = OsimReader(name).Read(doc);
  try {
    model.geometry = internal::ReadModelGeometry(name, doc, model);
  } catch (const ParseError& e) {
    model.warnings.push_back(std::string(e.what()) + " (the model's geometry is left out)");
  }
  return model;
}

}  // namespace

Model ReadOsim(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open model file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return ParseOsim(path, s.str());
}

void AppendForceSet(Model& model, const std::string& path, bool replace) {
  tinyxml2::XMLDocument doc;
  internal::LoadXml(path, "force set file", doc);
  Model work = model;
  if (replace) {
    work.muscles.clear();
    work.actuators.clear();
    work.other_forces.clear();
  }
  OsimReader(path).AppendForces(work, doc);
  model = std::move(work);
}

void UpdateMarkerSet(Model& model, const std::string& path) {
  tinyxml2::XMLDocument doc;
  internal::LoadXml(path, "marker set file", doc);
  OsimReader(path).UpdateMarkers(model, doc);
}

Model ParseOsim(const std::string& name, const std::string& content) {
  if (content.empty()) throw ParseError(name, "empty model file");
  tinyxml2::XMLDocument doc;
  doc.Parse(content.c_str(), content.size());
  return ParseDocument(name, doc);
}

}  // namespace msk
