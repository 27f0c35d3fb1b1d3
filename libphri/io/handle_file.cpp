#include "phri/io/handle_file.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "phri/core/error.hpp"

namespace phri {
namespace {

using nlohmann::json;

// Line and column of a byte offset, for JSON syntax errors.
std::pair<int, int> LineColumn(const std::string& text, std::size_t offset) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

class Fields {
 public:
  Fields(const std::string& file, const json& root) : file_(file), root_(root) {}

  const json& Get(const json& obj, const std::string& key, const std::string& where) const {
    if (!obj.is_object() || !obj.contains(key)) throw ParseError(file_, "missing field '" + where + key + "'");
    return obj.at(key);
  }
  double Number(const json& obj, const std::string& key, const std::string& where = "") const {
    const json& v = Get(obj, key, where);
    if (!v.is_number()) throw ParseError(file_, "field '" + where + key + "' must be a number");
    const double x = v.get<double>();
    // A handle's metres, kilograms and radians: anything beyond ±1e6 is a corrupt file.
    if (!(std::abs(x) <= 1e6)) throw ParseError(file_, "field '" + where + key + "' is " + std::to_string(x) + "; expected a value within ±1e6");
    return x;
  }
  Eigen::Vector3d Vec3(const json& obj, const std::string& key, const std::string& where = "") const {
    const json& v = Get(obj, key, where);
    if (!v.is_array() || v.size() != 3) throw ParseError(file_, "field '" + where + key + "' must be an array of 3 numbers");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number()) throw ParseError(file_, "field '" + where + key + "' must be an array of 3 numbers");
      out[i] = v[i].get<double>();
      if (!(std::abs(out[i]) <= 1e6)) throw ParseError(file_, "field '" + where + key + "' holds " + std::to_string(out[i]) + "; expected values within ±1e6");
    }
    return out;
  }
  const json& root() const { return root_; }

 private:
  std::string file_;
  const json& root_;
};

}  // namespace

HandleDescription ReadHandle(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "cannot open handle description");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, col] = LineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    const auto colon = what.find("syntax error");
    throw ParseError(path, line, col, colon == std::string::npos ? what : what.substr(colon));
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw ParseError(path, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) throw ParseError(path, "a handle description must be a JSON object");
  const Fields f(path, root);
  HandleDescription h;
  // A field of the wrong JSON type ("name": 0) is a bad file, not an internal error.
  if (root.contains("name") && !root.at("name").is_string()) throw ParseError(path, "field 'name' must be a string");
  h.name = root.value("name", std::string("handle"));
  const json& mount = f.Get(root, "sensor_in_endpoint", "");
  const Eigen::Vector3d xyz = f.Vec3(mount, "xyz", "sensor_in_endpoint."), rpy = f.Vec3(mount, "rpy", "sensor_in_endpoint.");
  // URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z: R = Rz(y) Ry(p) Rx(r).
  h.X_ES.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  h.X_ES.translation() = xyz;
  h.mass = f.Number(root, "mass");
  if (!(h.mass >= 0)) throw ParseError(path, "field 'mass' must be non-negative, got " + std::to_string(h.mass));
  h.mass_center = f.Vec3(root, "mass_center");
  h.grip_point = f.Vec3(root, "grip_point");
  const json& I = f.Get(root, "inertia", "");
  const double ixx = f.Number(I, "ixx", "inertia."), iyy = f.Number(I, "iyy", "inertia."), izz = f.Number(I, "izz", "inertia.");
  const double ixy = f.Number(I, "ixy", "inertia."), ixz = f.Number(I, "ixz", "inertia."), iyz = f.Number(I, "iyz", "inertia.");
  h.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  // A physical central inertia has non-negative principal moments obeying the triangle inequality.
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(h.inertia).eigenvalues();
  const double tol = 1e-12 * std::max(1.0, p.cwiseAbs().maxCoeff());
  if (p.minCoeff() < -tol || p[0] + p[1] < p[2] - tol)
    throw ParseError(path, "field 'inertia' is not a physical inertia (principal moments " + std::to_string(p[0]) + ", " +
                               std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")");
  return h;
}

}  // namespace phri
