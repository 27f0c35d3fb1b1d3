// Writes a Model as an OpenSim 4.x document (Version 40000) in the layout OpenSim 4.6 itself
// writes: ground, the body set with each body's wrap objects, the joint set with each joint's
// offset frames and coordinates, couplers, forces, markers. Everything a joint, marker or path
// point was attached to is a body here (the reader folds offset frames into their bodies), so
// the joints carry the only offset frames. Numbers are written in their shortest exact form,
// so that reading the file back gives the same doubles.

#include <cmath>
#include <sstream>

#include "io/internal/muscle_property_tags.hpp"
#include "io/internal/osim_xml.hpp"
#include "msk/core/error.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/model/joint_axes.hpp"

namespace msk {
namespace {

std::string Num(double v) { return internal::ShortestNumber(v); }

std::string Nums(const std::vector<double>& v) {
  std::string s;
  for (size_t k = 0; k < v.size(); ++k) s += (k ? " " : "") + Num(v[k]);
  return s;
}

std::string Vec(const Eigen::Vector3d& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// For the header comment: "--" may not appear inside an XML comment.
std::string CommentSafe(std::string s) {
  for (size_t k = s.find("--"); k != std::string::npos; k = s.find("--", k)) s.replace(k, 2, "- -");
  return s;
}

// The angles as read while they still give the rotation (bit for bit), else ones recomputed from it.
Eigen::Vector3d Angles(const Transform& X, const Eigen::Vector3d& as_read) {
  if (internal::FromXyzBodyRotation(as_read, Eigen::Vector3d::Zero()).linear() == X.linear()) return as_read;
  return internal::ToXyzBodyRotation(X);
}

const char* Flag(bool b) { return b ? "true" : "false"; }


class OsimWriter {
 public:
  OsimWriter(const Model& model, std::ostream& out) : m_(model), o_(out) {}

  void Write() {
    o_ << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n";
    Header();
    Open("OpenSimDocument Version=\"40000\"", "OpenSimDocument");
    Open("Model name=\"" + Escape(m_.name) + "\"", "Model");
    Leaf("gravity", Vec(m_.gravity));
    Open("Ground name=\"ground\"", "Ground");
    Geometry(0);
    WrapObjects(0);
    Close();
    Set("BodySet", "bodyset", [&] {
      for (int b = 1; b < m_.num_bodies(); ++b) WriteBody(b);
    });
    Set("JointSet", "jointset", [&] {
      for (const Joint& j : m_.joints) WriteJoint(j);
    });
    Set("ConstraintSet", "constraintset", [&] {
      for (const CouplerConstraint& c : m_.couplers) WriteCoupler(c);
    });
    Set("ForceSet", "forceset", [&] {
      for (const Muscle& mu : m_.muscles) WriteMuscle(mu);
      for (const Actuator& a : m_.actuators) WriteActuator(a);
      for (const CoordinateLimitForce& f : m_.coordinate_limit_forces) WriteLimitForce(f);
      for (const OtherForce& f : m_.other_forces) WriteOtherForce(f);
    });
    Markers();
    Close();
    Close();
  }

  // A MarkerSet document on its own (MarkerPlacer's output_marker_file).
  void WriteMarkerSetDocument() {
    o_ << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n";
    Open("OpenSimDocument Version=\"40000\"", "OpenSimDocument");
    Markers();
    Close();
  }

 private:
  void Markers() {
    Set("MarkerSet", "markerset", [&] {
      for (const Marker& k : m_.markers) {
        Open("Marker name=\"" + Escape(k.name) + "\"", "Marker");
        Leaf("socket_parent_frame", BodyPath(k.body));
        Leaf("location", Vec(k.location));
        Leaf("fixed", Flag(k.fixed));
        Close();
      }
    });
  }

  // What the file does not hold that the model it came from did: the reader's notes on the
  // elements it skipped, and the forces that cannot be written back.
  void Header() {
    std::vector<std::string> lines;
    for (const std::string& w : m_.warnings) lines.push_back(w);
    o_ << "<!-- Written by libmsk (msk::WriteOsim)" << (m_.source_file.empty() ? "" : " from " + CommentSafe(m_.source_file)) << ".\n"
       << "     Visual geometry (meshes, colours, display preferences) is not kept by the reader and not written.\n";
    if (lines.empty()) o_ << "     Nothing else that was read was left out.\n";
    else o_ << "     Left out, as the reader noted when reading:\n";
    for (const std::string& l : lines) o_ << "       " << CommentSafe(l) << "\n";
    o_ << "-->\n";
  }

  void Indent() { o_ << std::string(2 * depth_, ' '); }
  void Open(const std::string& head, const std::string& tag) {
    Indent();
    o_ << "<" << head << ">\n";
    tags_.push_back(tag);
    ++depth_;
  }
  void Close() {
    --depth_;
    Indent();
    o_ << "</" << tags_.back() << ">\n";
    tags_.pop_back();
  }
  void Leaf(const std::string& tag, const std::string& text) {
    Indent();
    o_ << "<" << tag << ">" << Escape(text) << "</" << tag << ">\n";
  }
  template <class F>
  void Set(const char* tag, const char* name, F body) {
    Open(std::string(tag) + " name=\"" + name + "\"", tag);
    Open("objects", "objects");
    body();
    Close();
    Indent();
    o_ << "<groups />\n";
    Close();
  }

  std::string BodyPath(int b) const { return b == 0 ? "/ground" : "/bodyset/" + m_.bodies[static_cast<size_t>(b)].name; }
  std::string CoordinatePath(int c) const {
    const Coordinate& q = m_.coordinates[static_cast<size_t>(c)];
    return "/jointset/" + m_.joints[static_cast<size_t>(q.joint)].name + "/" + q.name;
  }

  // A function element; `name` is its name attribute (OpenSim names a joint axis' "function").
  void WriteFunction(const Function& f, const std::string& name = "function") {
    const std::string attr = " name=\"" + name + "\"";
    switch (f.kind()) {
      case Function::Kind::kConstant:
        Open("Constant" + attr, "Constant");
        Leaf("value", Num(f.intercept()));
        break;
      case Function::Kind::kLinear:
        Open("LinearFunction" + attr, "LinearFunction");
        Leaf("coefficients", Num(f.slope()) + " " + Num(f.intercept()));
        break;
      case Function::Kind::kSimmSpline:
      case Function::Kind::kNaturalCubicSpline:
      case Function::Kind::kPiecewiseLinear: {
        const char* tag = f.kind() == Function::Kind::kSimmSpline ? "SimmSpline"
                          : f.kind() == Function::Kind::kNaturalCubicSpline ? "NaturalCubicSpline"
                                                                              : "PiecewiseLinearFunction";
        Open(tag + attr, tag);
        Leaf("x", Nums(f.knots_x()));
        Leaf("y", Nums(f.knots_y()));
        break;
      }
      case Function::Kind::kPolynomial:
        Open("PolynomialFunction" + attr, "PolynomialFunction");
        Leaf("coefficients", Nums(f.coefficients()));
        break;
      case Function::Kind::kMultiplier:
        Open("MultiplierFunction" + attr, "MultiplierFunction");
        Open("function", "function");
        WriteFunction(f.inner());
        Close();
        Leaf("scale", Num(f.scale()));
        break;
    }
    Close();
  }
  void FunctionProperty(const std::string& tag, const Function& f) {
    Open(tag, tag);
    WriteFunction(f);
    Close();
  }

  void WrapObjects(int body) {
    bool any = false;
    for (const WrapObject& w : m_.wrap_objects) any = any || w.body == body;
    if (!any) return;
    Set("WrapObjectSet", "wrapobjectset", [&] {
      for (const WrapObject& w : m_.wrap_objects) {
        if (w.body != body) continue;
        const char* tag = w.shape == WrapShape::kCylinder ? "WrapCylinder"
                          : w.shape == WrapShape::kSphere ? "WrapSphere"
                          : w.shape == WrapShape::kEllipsoid ? "WrapEllipsoid"
                                                             : "WrapTorus";
        Open(std::string(tag) + " name=\"" + Escape(w.name) + "\"", tag);
        Leaf("active", Flag(w.active));
        Leaf("xyz_body_rotation", Vec(Angles(w.X_BW, w.xyz_body_rotation)));
        Leaf("translation", Vec(w.X_BW.translation()));
        Leaf("quadrant", w.quadrant.axis < 0 ? "all" : std::string(w.quadrant.sign < 0 ? "-" : "+") + "xyz"[w.quadrant.axis]);
        switch (w.shape) {
          case WrapShape::kCylinder: Leaf("radius", Num(w.radius)), Leaf("length", Num(w.length)); break;
          case WrapShape::kSphere: Leaf("radius", Num(w.radius)); break;
          case WrapShape::kEllipsoid: Leaf("dimensions", Vec(w.dimensions)); break;
          case WrapShape::kTorus: Leaf("inner_radius", Num(w.inner_radius)), Leaf("outer_radius", Num(w.outer_radius)); break;
        }
        Close();
      }
    });
  }

  void WriteBody(int b) {
    const Body& body = m_.bodies[static_cast<size_t>(b)];
    Open("Body name=\"" + Escape(body.name) + "\"", "Body");
    Leaf("mass", Num(body.mass));
    Leaf("mass_center", Vec(body.mass_center));
    const Eigen::Matrix3d& I = body.inertia;
    Leaf("inertia", Nums({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}));
    Geometry(b);
    WrapObjects(b);
    Close();
  }

  // The body's geometry: on the body itself where it sits at the body's frame, else on a
  // PhysicalOffsetFrame of its own among the body's components.
  void Geometry(int b) {
    std::vector<const AttachedGeometry*> direct, offset;
    for (const AttachedGeometry& g : m_.geometry) {
      if (g.body != b) continue;
      (g.X_BG.isApprox(Transform::Identity(), 1e-15) ? direct : offset).push_back(&g);
    }
    if (!direct.empty()) {
      Open("attached_geometry", "attached_geometry");
      for (const AttachedGeometry* g : direct) GeometryElement(*g);
      Close();
    }
    if (offset.empty()) return;
    Open("components", "components");
    for (const AttachedGeometry* g : offset) {
      Open("PhysicalOffsetFrame name=\"" + Escape(g->name + "_frame") + "\"", "PhysicalOffsetFrame");
      Leaf("socket_parent", "..");
      Leaf("translation", Vec(g->X_BG.translation()));
      Leaf("orientation", Vec(internal::ToXyzBodyRotation(g->X_BG)));
      Open("attached_geometry", "attached_geometry");
      GeometryElement(*g);
      Close();
      Close();
    }
    Close();
  }

  void GeometryElement(const AttachedGeometry& g) {
    static const char* kTag[] = {"Mesh", "Sphere", "Cylinder", "Brick", "Ellipsoid"};
    const std::string tag = kTag[static_cast<int>(g.shape)];
    Open(tag + " name=\"" + Escape(g.name) + "\"", tag);
    Leaf("socket_frame", "..");
    Leaf("scale_factors", Vec(g.scale));
    Open("Appearance", "Appearance");
    Leaf("opacity", Num(g.rgba[3]));
    Leaf("color", Vec(g.rgba.head<3>()));
    Close();
    switch (g.shape) {
      case GeometryShape::kMesh: Leaf("mesh_file", Escape(g.mesh_file)); break;
      case GeometryShape::kSphere: Leaf("radius", Num(g.dimensions.x())); break;
      case GeometryShape::kCylinder: Leaf("radius", Num(g.dimensions.x())), Leaf("half_height", Num(g.dimensions.y())); break;
      case GeometryShape::kBrick: Leaf("half_lengths", Vec(g.dimensions)); break;
      case GeometryShape::kEllipsoid: Leaf("radii", Vec(g.dimensions)); break;
    }
    Close();
  }

  void OffsetFrame(const std::string& name, int body, const Transform& X, const Eigen::Vector3d& angles) {
    Open("PhysicalOffsetFrame name=\"" + Escape(name) + "\"", "PhysicalOffsetFrame");
    Leaf("socket_parent", BodyPath(body));
    Leaf("translation", Vec(X.translation()));
    Leaf("orientation", Vec(Angles(X, angles)));
    Close();
  }

  void WriteJoint(const Joint& j) {
    // A joint type's own element where its axes are still the type's; a CustomJoint otherwise.
    const bool standard = j.type == JointType::kCustom ? false : HasStandardAxes(j);
    const std::string tag = standard ? to_string(j.type) : "CustomJoint";
    const std::string parent = m_.bodies[static_cast<size_t>(j.parent_body)].name + "_offset";
    const std::string child = m_.bodies[static_cast<size_t>(j.child_body)].name + "_offset";
    Open(tag + " name=\"" + Escape(j.name) + "\"", tag);
    Leaf("socket_parent_frame", parent);
    Leaf("socket_child_frame", child);
    if (!j.coordinates.empty()) {
      Open("coordinates", "coordinates");
      for (int c : j.coordinates) {
        const Coordinate& q = m_.coordinates[static_cast<size_t>(c)];
        Open("Coordinate name=\"" + Escape(q.name) + "\"", "Coordinate");
        Leaf("default_value", Num(q.default_value));
        Leaf("default_speed_value", "0");
        Leaf("range", Num(q.range_min) + " " + Num(q.range_max));
        Leaf("clamped", Flag(q.clamped));
        Leaf("locked", Flag(q.locked));
        Leaf("prescribed", "false");
        Close();
      }
      Close();
    }
    Open("frames", "frames");
    OffsetFrame(parent, j.parent_body, j.X_PF, j.orientation_in_parent);
    OffsetFrame(child, j.child_body, j.X_BM, j.orientation_in_child);
    Close();
    if (!standard) {
      static const char* kNames[6] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};
      Open("SpatialTransform", "SpatialTransform");
      for (size_t k = 0; k < 6; ++k) {
        const TransformAxis& a = j.axes[k];
        Open(std::string("TransformAxis name=\"") + kNames[k] + "\"", "TransformAxis");
        Leaf("coordinates", a.coordinate >= 0 ? m_.coordinates[static_cast<size_t>(a.coordinate)].name : "");
        Leaf("axis", Vec(a.file_axis.norm() > 0 && a.file_axis.normalized() == a.axis ? a.file_axis : a.axis));
        WriteFunction(a.function);
        Close();
      }
      Close();
    }
    Close();
  }

  void WriteCoupler(const CouplerConstraint& c) {
    Open("CoordinateCouplerConstraint name=\"" + Escape(c.name) + "\"", "CoordinateCouplerConstraint");
    Leaf("isEnforced", "true");
    FunctionProperty("coupled_coordinates_function", c.function);
    Leaf("independent_coordinate_names", m_.coordinates[static_cast<size_t>(c.independent)].name);
    Leaf("dependent_coordinate_name", m_.coordinates[static_cast<size_t>(c.dependent)].name);
    Leaf("scale_factor", Num(c.scale_factor));
    Close();
  }

  void WritePath(const PathDescription& path) {
    Open("GeometryPath name=\"geometrypath\"", "GeometryPath");
    Set("PathPointSet", "pathpointset", [&] {
      for (const PathPoint& p : path.points) {
        const char* tag = p.type == PathPointType::kFixed ? "PathPoint" : p.type == PathPointType::kConditional ? "ConditionalPathPoint" : "MovingPathPoint";
        Open(std::string(tag) + " name=\"" + Escape(p.name) + "\"", tag);
        Leaf("socket_parent_frame", BodyPath(p.body));
        if (p.type == PathPointType::kMoving) {
          static const char* kLoc[3] = {"x_location", "y_location", "z_location"};
          static const char* kCoord[3] = {"socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"};
          for (size_t k = 0; k < 3; ++k) FunctionProperty(kLoc[k], p.location_functions[k]);
          for (size_t k = 0; k < 3; ++k) Leaf(kCoord[k], CoordinatePath(p.location_coordinates[k]));
        } else {
          Leaf("location", Vec(p.location));
        }
        if (p.type == PathPointType::kConditional) {
          Leaf("socket_coordinate", CoordinatePath(p.coordinate));
          Leaf("range", Num(p.range_min) + " " + Num(p.range_max));
        }
        Close();
      }
    });
    if (!path.wraps.empty()) {
      Set("PathWrapSet", "pathwrapset", [&] {
        for (size_t k = 0; k < path.wraps.size(); ++k) {
          const PathWrap& w = path.wraps[k];
          Open("PathWrap name=\"pathwrap" + std::to_string(k + 1) + "\"", "PathWrap");
          Leaf("wrap_object", m_.wrap_objects[static_cast<size_t>(w.wrap_object)].name);
          Leaf("method", w.method);
          Leaf("range", std::to_string(w.range_begin) + " " + std::to_string(w.range_end));
          Close();
        }
      });
    }
    Close();
  }

  // The property bags the reader kept: numbers, text (flags, enumerations, vectors), functions.
  void Bag(const std::map<std::string, double>& numbers, const std::map<std::string, std::string>& text,
           const std::map<std::string, Function>& functions) {
    for (const auto& [tag, v] : numbers) Leaf(tag, Num(v));
    for (const auto& [tag, v] : text) Leaf(tag, v);
    for (const auto& [tag, f] : functions) {
      if (internal::OsimXml::IsFunction(tag.c_str())) WriteFunction(f, tag);  // a bare function child
      else FunctionProperty(tag, f);
    }
  }

  void WriteMuscle(const Muscle& mu) {
    const std::string tag = to_string(mu.model);  // OpenSim's class names
    Open(tag + " name=\"" + Escape(mu.name) + "\"", tag);
    Leaf("appliesForce", Flag(mu.applies_force));
    WritePath(mu.path);
    Leaf("max_isometric_force", Num(mu.max_isometric_force));
    Leaf("optimal_fiber_length", Num(mu.optimal_fiber_length));
    Leaf("tendon_slack_length", Num(mu.tendon_slack_length));
    const bool deprecated = mu.model == MuscleModel::kSchutte1993 || mu.model == MuscleModel::kDelp1990;
    Leaf(deprecated ? "pennation_angle" : "pennation_angle_at_optimal", Num(mu.pennation_angle_at_optimal));
    Leaf("max_contraction_velocity", Num(mu.max_contraction_velocity));
    Leaf("ignore_tendon_compliance", Flag(mu.ignore_tendon_compliance));
    internal::ForEachSetProperty(mu.settings, [&](const char* p, double v) { Leaf(p, Num(v)); });
    Bag(mu.properties, mu.text, mu.functions);
    internal::ForEachMillardCurve(mu.millard_curves, [&](const char* curve, const auto& set) { WriteCurve(mu, curve, set); });
    for (const auto& [curve, props] : mu.curves)
      if (!internal::IsMillardCurve(curve)) {
        Open(curve + " name=\"" + Escape(mu.name + "_" + curve) + "\"", curve);
        for (const auto& [p, v] : props) Leaf(p, Num(v));
        Close();
      }
    Close();
  }

  // A Millard curve element: its typed properties, then any others the file gave it.
  template <class K>
  void WriteCurve(const Muscle& mu, const char* curve, const PropertySet<K>& set) {
    const auto extra = mu.curves.find(curve);
    bool any = set.present || extra != mu.curves.end();
    for (const auto& v : set.values) any = any || v.has_value();
    if (!any) return;
    Open(std::string(curve) + " name=\"" + Escape(mu.name + "_" + curve) + "\"", curve);
    internal::ForEachSetProperty(set, [&](const char* p, double v) { Leaf(p, Num(v)); });
    if (extra != mu.curves.end())
      for (const auto& [p, v] : extra->second) Leaf(p, Num(v));
    Close();
  }

  void WriteActuator(const Actuator& a) {
    const std::string tag = a.type == ActuatorType::kCoordinate ? "CoordinateActuator"
                            : a.type == ActuatorType::kPoint    ? "PointActuator"
                            : a.type == ActuatorType::kTorque   ? "TorqueActuator"
                                                                : "PathActuator";
    Open(tag + " name=\"" + Escape(a.name) + "\"", tag);
    Leaf("appliesForce", Flag(a.applies_force));
    if (std::isfinite(a.min_control)) Leaf("min_control", Num(a.min_control));
    if (std::isfinite(a.max_control)) Leaf("max_control", Num(a.max_control));
    switch (a.type) {
      case ActuatorType::kCoordinate: Leaf("coordinate", m_.coordinates[static_cast<size_t>(a.coordinate)].name); break;
      case ActuatorType::kPoint:
        Leaf("body", m_.bodies[static_cast<size_t>(a.body)].name);
        Leaf("point", Vec(a.point));
        Leaf("point_is_global", Flag(a.point_is_global));
        Leaf("direction", Vec(a.direction));
        Leaf("force_is_global", Flag(a.force_is_global));
        break;
      case ActuatorType::kTorque:
        Leaf("bodyA", m_.bodies[static_cast<size_t>(a.body_a)].name);
        Leaf("bodyB", m_.bodies[static_cast<size_t>(a.body_b)].name);
        Leaf("axis", Vec(a.axis));
        Leaf("torque_is_global", Flag(a.torque_is_global));
        break;
      case ActuatorType::kPath: WritePath(a.path); break;
    }
    Leaf("optimal_force", Num(a.optimal_force));
    Close();
  }

  // Back to the file's units: per degree for a rotational coordinate (coordinate_limit_force.hpp).
  void WriteLimitForce(const CoordinateLimitForce& f) {
    const double w = m_.coordinates[static_cast<size_t>(f.coordinate)].motion_type == MotionType::kRotational ? M_PI / 180 : 1.0;
    Open("CoordinateLimitForce name=\"" + Escape(f.name) + "\"", "CoordinateLimitForce");
    Leaf("appliesForce", Flag(f.applies_force));
    Leaf("coordinate", m_.coordinates[static_cast<size_t>(f.coordinate)].name);
    Leaf("upper_stiffness", Num(f.k_upper * w));
    Leaf("upper_limit", Num(f.q_upper / w));
    Leaf("lower_stiffness", Num(f.k_lower * w));
    Leaf("lower_limit", Num(f.q_lower / w));
    Leaf("damping", Num(f.damping * w));
    Leaf("transition", Num(f.transition / w));
    Close();
  }

  void WriteOtherForce(const OtherForce& f) {
    const std::string tag = to_string(f.type);
    Open(tag + " name=\"" + Escape(f.name) + "\"", tag);
    Leaf("appliesForce", Flag(f.applies_force));
    if (!f.path.points.empty()) WritePath(f.path);
    if (!f.frames.empty()) {
      Open("frames", "frames");
      for (const ForceFrame& fr : f.frames) OffsetFrame(fr.name, fr.body, fr.X_BF, fr.xyz);
      Close();
    }
    if (f.resting_length) Leaf("resting_length", Num(*f.resting_length));
    Bag(f.properties, f.text, f.functions);
    Close();
  }

  const Model& m_;
  std::ostream& o_;
  int depth_ = 0;
  std::vector<std::string> tags_;
};

}  // namespace

std::string FormatOsim(const Model& model) {
  std::ostringstream s;
  OsimWriter(model, s).Write();
  return s.str();
}

std::string FormatMarkerSet(const Model& model) {
  std::ostringstream s;
  OsimWriter(model, s).WriteMarkerSetDocument();
  return s.str();
}

void WriteOsim(const Model& model, const std::string& path) {
  const std::string text = FormatOsim(model);
  WriteFileAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace msk
