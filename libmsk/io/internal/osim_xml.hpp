#pragma once
// Reading values out of an OpenSim XML document with errors that name the file, the line
// and the element (tinyxml2 keeps line numbers).

#include <tinyxml2.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/core/error.hpp"
#include "msk/core/frames.hpp"
#include "msk/model/function.hpp"
#include "msk/model/model.hpp"

namespace msk::internal {

class OsimXml {
 public:
  explicit OsimXml(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void Fail(const tinyxml2::XMLElement* e, const std::string& message) const {
    throw ParseError(file_, e ? e->GetLineNum() : 0, 0, message);
  }
  /// "<Tag name='x'>" for messages.
  static std::string Describe(const tinyxml2::XMLElement* e);

  const tinyxml2::XMLElement* Child(const tinyxml2::XMLElement* e, const char* tag) const { return e->FirstChildElement(tag); }
  const tinyxml2::XMLElement* RequireChild(const tinyxml2::XMLElement* e, const char* tag) const;
  std::string Text(const tinyxml2::XMLElement* e) const;
  std::vector<double> Numbers(const tinyxml2::XMLElement* e) const;
  double Number(const tinyxml2::XMLElement* e) const;
  bool Bool(const tinyxml2::XMLElement* e) const;
  /// Three numbers, each finite and within ±kMaxMagnitude.
  Eigen::Vector3d Vec3(const tinyxml2::XMLElement* e) const;
  /// One number in [lo, hi] (finite when the bounds are).
  double FiniteNumber(const tinyxml2::XMLElement* e, double lo, double hi) const;
  double FiniteNumberOf(const tinyxml2::XMLElement* parent, const char* tag, double fallback, double lo, double hi) const;
  /// The largest magnitude a model's geometry, angle, mass or function value may have.
  static constexpr double kMaxMagnitude = 1e6;

  /// An element with neither text nor children: OpenSim's way of writing an optional
  /// property that is not set (e.g. <stiffness_at_one_norm_force></stiffness_at_one_norm_force>).
  /// The …Of readers below take it as absent and return their fallback.
  bool IsEmpty(const tinyxml2::XMLElement* e) const;
  double NumberOf(const tinyxml2::XMLElement* parent, const char* tag, double fallback) const;
  bool BoolOf(const tinyxml2::XMLElement* parent, const char* tag, bool fallback) const;
  Eigen::Vector3d Vec3Of(const tinyxml2::XMLElement* parent, const char* tag, const Eigen::Vector3d& fallback) const;
  std::string TextOf(const tinyxml2::XMLElement* parent, const char* tag, const std::string& fallback = "") const;

  /// True for element types that only describe how things look (ignored everywhere).
  static bool IsVisualOnly(const char* tag);
  /// True if `e` is one of the function types; ParseFunction reads it.
  static bool IsFunction(const char* tag);
  Function ParseFunction(const tinyxml2::XMLElement* e) const;
  /// The function element inside `holder` (e.g. <coupled_coordinates_function>), required.
  Function FunctionIn(const tinyxml2::XMLElement* holder) const;

 private:
  std::string file_;
};

/// Body-fixed x-y-z rotation (OpenSim's orientation / xyz_body_rotation) and translation.
Transform FromXyzBodyRotation(const Eigen::Vector3d& angles, const Eigen::Vector3d& translation);
/// `v` in the shortest text that reads back to the same double ("NaN", "Inf", "-Inf" as OpenSim writes them).
std::string ShortestNumber(double v);
/// The body-fixed x-y-z angles of X's rotation (the inverse of FromXyzBodyRotation; the middle
/// angle in [−π/2, π/2]).
Eigen::Vector3d ToXyzBodyRotation(const Transform& X);
/// The attached geometry of a parsed model document (model_geometry_file.cpp).
std::vector<AttachedGeometry> ReadModelGeometry(const std::string& file, const tinyxml2::XMLDocument& doc, const Model& model);
/// Last component of a socket path: "/jointset/elbow/elbow_flexion" -> "elbow_flexion".
std::string LastPathComponent(const std::string& path);

}  // namespace msk::internal
