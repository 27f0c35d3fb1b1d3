#include "io/internal/osim_xml.hpp"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <sstream>

namespace msk::internal {

std::string OsimXml::Describe(const tinyxml2::XMLElement* e) {
  const char* name = e->Attribute("name");
  return std::string("<") + e->Name() + (name ? std::string(" name='") + name + "'" : std::string()) + ">";
}

const tinyxml2::XMLElement* OsimXml::RequireChild(const tinyxml2::XMLElement* e, const char* tag) const {
  const auto* c = e->FirstChildElement(tag);
  if (!c) Fail(e, Describe(e) + " has no <" + tag + ">");
  return c;
}

std::string OsimXml::Text(const tinyxml2::XMLElement* e) const {
  const char* t = e->GetText();
  std::string s = t ? t : "";
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<double> OsimXml::Numbers(const tinyxml2::XMLElement* e) const {
  std::vector<double> out;
  const std::string text = Text(e);
  const char* p = text.c_str();
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (!*p) break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || (*end && !std::strchr(" \t\r\n", *end)))
      Fail(e, "<" + std::string(e->Name()) + "> holds '" + text + "'; expected numbers");
    // NaN means nothing in a model; ±Inf is OpenSim's way of saying "unbounded" (controls),
    // which the readers of geometry and mass refuse on their own (Vec3, FiniteNumber).
    if (std::isnan(v)) Fail(e, "<" + std::string(e->Name()) + "> holds NaN");
    out.push_back(v);
    p = end;
  }
  return out;
}

double OsimXml::Number(const tinyxml2::XMLElement* e) const {
  const auto v = Numbers(e);
  if (v.size() != 1) Fail(e, "<" + std::string(e->Name()) + "> must hold one number, found " + std::to_string(v.size()));
  return v[0];
}

bool OsimXml::Bool(const tinyxml2::XMLElement* e) const {
  const std::string t = Text(e);
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  Fail(e, "<" + std::string(e->Name()) + "> must be true or false, not '" + t + "'");
}

Eigen::Vector3d OsimXml::Vec3(const tinyxml2::XMLElement* e) const {
  const auto v = Numbers(e);
  if (v.size() != 3) Fail(e, "<" + std::string(e->Name()) + "> must hold 3 numbers, found " + std::to_string(v.size()));
  // Positions, axes, angles and gravity: finite and of a physical size (a body 1e6 m away, or an
  // angle of 1e6 rad, is a corrupt file, and would stall or overflow the kinematics).
  for (double x : v)
    if (!(std::abs(x) <= kMaxMagnitude)) Fail(e, "<" + std::string(e->Name()) + "> holds " + std::to_string(x) + "; expected finite values within ±1e6");
  return {v[0], v[1], v[2]};
}

double OsimXml::FiniteNumber(const tinyxml2::XMLElement* e, double lo, double hi) const {
  const double v = Number(e);
  if (!(v >= lo && v <= hi))
    Fail(e, "<" + std::string(e->Name()) + "> is " + std::to_string(v) + "; expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

double OsimXml::FiniteNumberOf(const tinyxml2::XMLElement* parent, const char* tag, double fallback, double lo, double hi) const {
  const auto* c = parent->FirstChildElement(tag);
  return c && !IsEmpty(c) ? FiniteNumber(c, lo, hi) : fallback;
}

double OsimXml::NumberOf(const tinyxml2::XMLElement* parent, const char* tag, double fallback) const {
  const auto* c = parent->FirstChildElement(tag);
  return c && !IsEmpty(c) ? Number(c) : fallback;
}

bool OsimXml::BoolOf(const tinyxml2::XMLElement* parent, const char* tag, bool fallback) const {
  const auto* c = parent->FirstChildElement(tag);
  return c && !IsEmpty(c) ? Bool(c) : fallback;
}

Eigen::Vector3d OsimXml::Vec3Of(const tinyxml2::XMLElement* parent, const char* tag, const Eigen::Vector3d& fallback) const {
  const auto* c = parent->FirstChildElement(tag);
  return c && !IsEmpty(c) ? Vec3(c) : fallback;
}

std::string OsimXml::TextOf(const tinyxml2::XMLElement* parent, const char* tag, const std::string& fallback) const {
  const auto* c = parent->FirstChildElement(tag);
  return c && !IsEmpty(c) ? Text(c) : fallback;
}

bool OsimXml::IsEmpty(const tinyxml2::XMLElement* e) const { return !e->FirstChildElement() && Text(e).empty(); }

bool OsimXml::IsVisualOnly(const char* tag) {
  static const char* kVisual[] = {"FrameGeometry", "attached_geometry", "Appearance", "SurfaceProperties", "Mesh",
                                  "Sphere", "Cylinder", "Brick", "Ellipsoid", "Arrow", "Cone", "Torus", "LineGeometry",
                                  "display_preference", "color", "visible", "opacity", "VisibleObject", "groups"};
  for (const char* v : kVisual)
    if (std::strcmp(tag, v) == 0) return true;
  return false;
}

bool OsimXml::IsFunction(const char* tag) {
  static const char* kFunctions[] = {"Constant", "LinearFunction", "SimmSpline", "NaturalCubicSpline",
                                     "PolynomialFunction", "MultiplierFunction", "PiecewiseLinearFunction"};
  for (const char* f : kFunctions)
    if (std::strcmp(tag, f) == 0) return true;
  return false;
}

Function OsimXml::ParseFunction(const tinyxml2::XMLElement* e) const {
  const std::string tag = e->Name();
  try {
    if (tag == "Constant") return Function::Constant(FiniteNumber(RequireChild(e, "value"), -kMaxMagnitude, kMaxMagnitude));
    if (tag == "LinearFunction") {
      const auto c = Numbers(RequireChild(e, "coefficients"));
      if (c.size() != 2) Fail(e, "<LinearFunction> needs 2 coefficients (slope intercept), found " + std::to_string(c.size()));
      for (double k : c)
        if (!(std::abs(k) <= kMaxMagnitude)) Fail(e, "<LinearFunction> coefficient " + std::to_string(k) + "; expected finite values within ±1e6");
      return Function::Linear(c[0], c[1]);
    }
    if (tag == "SimmSpline" || tag == "NaturalCubicSpline" || tag == "PiecewiseLinearFunction") {
      auto x = Numbers(RequireChild(e, "x"));
      auto y = Numbers(RequireChild(e, "y"));
      for (const auto* v : {&x, &y})
        for (double k : *v)
          if (!(std::abs(k) <= kMaxMagnitude)) Fail(e, "<" + tag + "> has a knot of " + std::to_string(k) + "; expected finite values within ±1e6");
      if (tag == "SimmSpline") return Function::SimmSpline(std::move(x), std::move(y));
      if (tag == "NaturalCubicSpline") return Function::NaturalCubicSpline(std::move(x), std::move(y));
      return Function::PiecewiseLinear(std::move(x), std::move(y));
    }
    if (tag == "PolynomialFunction") {
      auto c = Numbers(RequireChild(e, "coefficients"));
      for (double k : c)
        if (!(std::abs(k) <= kMaxMagnitude)) Fail(e, "<PolynomialFunction> coefficient " + std::to_string(k) + "; expected finite values within ±1e6");
      return Function::Polynomial(std::move(c));
    }
    if (tag == "MultiplierFunction") {
      const auto* holder = RequireChild(e, "function");
      return Function::Multiplier(FunctionIn(holder), NumberOf(e, "scale", 1.0));
    }
  } catch (const std::invalid_argument& err) {
    Fail(e, std::string("bad <") + tag + ">: " + err.what());
  }
  Fail(e, "unknown function type <" + tag +
              ">; supported: Constant, LinearFunction, SimmSpline, NaturalCubicSpline, PolynomialFunction, "
              "MultiplierFunction, PiecewiseLinearFunction");
}

Function OsimXml::FunctionIn(const tinyxml2::XMLElement* holder) const {
  const auto* f = holder->FirstChildElement();
  if (!f) Fail(holder, "<" + std::string(holder->Name()) + "> holds no function");
  return ParseFunction(f);
}

Transform FromXyzBodyRotation(const Eigen::Vector3d& a, const Eigen::Vector3d& translation) {
  Transform X = Transform::Identity();
  X.linear() = (Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  X.translation() = translation;
  return X;
}

std::string ShortestNumber(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Eigen::Vector3d ToXyzBodyRotation(const Transform& X) {
  // R = Rx(a)·Ry(b)·Rz(c): R02 = sin b, R12 = −sin a cos b, R22 = cos a cos b,
  // R01 = −cos b sin c, R00 = cos b cos c.
  const Eigen::Matrix3d R = X.linear();
  const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  if (std::abs(R(0, 2)) < 1.0 - 1e-12) return {std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0))};
  // Gimbal lock (b = ±π/2): row 1 is (sin(a ± c), cos(a ± c), 0), only a ± c is defined; c = 0.
  return {std::atan2(R(0, 2) > 0 ? R(1, 0) : -R(1, 0), R(1, 1)), b, 0.0};
}

std::string LastPathComponent(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace msk::internal
