#include "msk/scale/model_scaling.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>

#include "msk/path/moment_arm.hpp"

namespace msk {
namespace {

// SimTK's isNumericallyEqual at its default tolerance (SignificantReal = ε^(7/8)), relative above 1.
bool NumericallyEqual(double a, double b) {
  const double tol = std::pow(std::numeric_limits<double>::epsilon(), 7.0 / 8.0);
  const double scale = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) <= (scale < 1 ? tol : tol * scale);
}

// f·factor as OpenSim writes it: an existing MultiplierFunction gets its scale multiplied,
// anything else is wrapped in one.
Function Multiply(const Function& f, double factor) {
  if (f.kind() == Function::Kind::kMultiplier) return Function::Multiplier(f.inner(), f.scale() * factor);
  return Function::Multiplier(f, factor);
}

// The lengths the postscale ratio compares: muscles', then the ligaments' (other forces with a
// path whose resting length OpenSim rescales), at the default pose, OpenSim's convention.
Eigen::VectorXd ScaledPathLengths(const Model& model) {
  std::vector<const PathDescription*> paths;
  for (const Muscle& m : model.muscles) paths.push_back(&m.path);
  for (const OtherForce& f : model.other_forces)
    if (f.type == PassiveForceType::kLigament && !f.path.points.empty()) paths.push_back(&f.path);
  PathWorkspace ws(model, PathConvention::kOpenSim);
  Eigen::VectorXd L(static_cast<Eigen::Index>(paths.size()));
  CalcPathLengths(model, paths, model.DefaultCoordinates(), ws, L);
  return L;
}

// The size of a wrap surface along its own axis k under body factors s: |R_BW column k ⊙ s|.
double AlongAxis(const WrapObject& w, int k, const Eigen::Vector3d& s) { return w.X_BW.linear().col(k).cwiseProduct(s).norm(); }

}  // namespace

Eigen::Matrix3d ScaleInertia(const Eigen::Matrix3d& inertia, double mass, const Eigen::Vector3d& s, double mass_factor) {
  const double new_mass = mass * mass_factor;
  Eigen::Matrix3d I = inertia;
  if (new_mass <= std::numeric_limits<double>::epsilon()) return Eigen::Matrix3d::Zero();
  if (NumericallyEqual(s[0], s[1]) && NumericallyEqual(s[1], s[2])) return I * mass_factor * (s[0] * s[0]);
  // A cylinder about its mass centre: the smallest diagonal term is its axis a, ½·m·r² about
  // it; another diagonal term o is m·(ℓ²/12 + r²/4). Radius and length come from the unscaled
  // mass, the scaled terms from the scaled one; ties pick the first axis as OpenSim does.
  const int a = I(0, 0) <= I(1, 1) ? (I(0, 0) <= I(2, 2) ? 0 : 2) : (I(1, 1) <= I(2, 2) ? 1 : 2);
  const int o = a == 0 ? 1 : 0;
  const double r2 = 2.0 * I(a, a) / mass, radius = r2 < 0 ? 0.0 : std::sqrt(r2);
  const double l2 = 12.0 * (I(o, o) - 0.25 * mass * radius * radius) / mass;
  const double length = (l2 < 0 ? 0.0 : std::sqrt(l2)) * s[a];
  const int u = (a + 1) % 3, v = (a + 2) % 3;  // the two cross-section axes
  const double rad_sqr = radius * s[std::min(u, v)] * radius * s[std::max(u, v)];
  for (int k = 0; k < 3; ++k) I(k, k) = k == a ? 0.5 * new_mass * rad_sqr : new_mass * (length * length / 12.0 + 0.25 * rad_sqr);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        I(i, j) *= s[i] * s[j];
        I(i, j) *= mass_factor;
      }
  return I;
}

Model ScaleModel(const Model& source, const std::vector<BodyScale>& scales, const ScaleModelOptions& options) {
  Model model = source;
  // Factors per body; 1 for the bodies the set does not name (OpenSim's scale set holds every
  // frame, at 1 unless given).
  std::vector<Eigen::Vector3d> s(static_cast<size_t>(model.num_bodies()), Eigen::Vector3d::Ones());
  for (const BodyScale& b : scales) {
    if (!b.factors.allFinite() || (b.factors.array() == 0).any())
      throw std::invalid_argument("scale factors of '" + b.segment + "' must be finite and non-zero");
    const int i = model.FindBody(b.segment);
    if (i > 0) s[static_cast<size_t>(i)] = b.factors;
  }
  const Eigen::VectorXd before = ScaledPathLengths(source);

  for (int b = 1; b < model.num_bodies(); ++b) model.bodies[static_cast<size_t>(b)].mass_center = model.bodies[static_cast<size_t>(b)].mass_center.cwiseProduct(s[static_cast<size_t>(b)]);
  // Geometry grows with its body, as OpenSim's scaling does to attached geometry and offset frames.
  for (AttachedGeometry& g : model.geometry) {
    const Eigen::Vector3d& sb = s[static_cast<size_t>(g.body)];
    g.scale = g.scale.cwiseProduct(sb);
    g.X_BG.translation() = g.X_BG.translation().cwiseProduct(sb);
  }
  for (Joint& j : model.joints) {
    const Eigen::Vector3d& sp = s[static_cast<size_t>(j.parent_body)];
    j.X_PF.translation() = j.X_PF.translation().cwiseProduct(sp);
    j.X_BM.translation() = j.X_BM.translation().cwiseProduct(s[static_cast<size_t>(j.child_body)]);
    if (j.type != JointType::kCustom) continue;
    for (size_t k = 3; k < 6; ++k) {  // translations only; an identity axis is a degree of freedom
      TransformAxis& a = j.axes[k];
      if (a.function.IsIdentity()) continue;
      a.function = Multiply(a.function, a.axis.cwiseAbs().dot(sp));
    }
  }
  // A force's own offset frames (a BushingForce's) move with their bodies, as joint frames do.
  for (OtherForce& f : model.other_forces)
    for (ForceFrame& fr : f.frames) fr.X_BF.translation() = fr.X_BF.translation().cwiseProduct(s[static_cast<size_t>(fr.body)]);
  for (Marker& m : model.markers) m.location = m.location.cwiseProduct(s[static_cast<size_t>(m.body)]);
  auto scale_path = [&](PathDescription& path) {
    for (PathPoint& p : path.points) {
      const Eigen::Vector3d& f = s[static_cast<size_t>(p.body)];
      p.location = p.location.cwiseProduct(f);
      if (p.type != PathPointType::kMoving) continue;
      for (size_t k = 0; k < 3; ++k)
        if (p.location_coordinates[k] >= 0) p.location_functions[k] = Multiply(p.location_functions[k], f[static_cast<Eigen::Index>(k)]);
    }
  };
  for (Muscle& m : model.muscles) scale_path(m.path);
  for (OtherForce& f : model.other_forces) scale_path(f.path);
  for (Actuator& a : model.actuators) scale_path(a.path);
  for (WrapObject& w : model.wrap_objects) {
    const Eigen::Vector3d& f = s[static_cast<size_t>(w.body)];
    w.X_BW.translation() = w.X_BW.translation().cwiseProduct(f);
    switch (w.shape) {
      case WrapShape::kCylinder:
        w.radius *= 0.5 * (AlongAxis(w, 0, f) + AlongAxis(w, 1, f));
        w.length *= AlongAxis(w, 2, f);
        break;
      case WrapShape::kTorus: {
        const double xy = 0.5 * (AlongAxis(w, 0, f) + AlongAxis(w, 1, f));
        w.inner_radius *= xy;
        w.outer_radius *= xy;
        break;
      }
      case WrapShape::kEllipsoid:
        for (int k = 0; k < 3; ++k) w.dimensions[k] *= AlongAxis(w, k, f);
        break;
      case WrapShape::kSphere: w.radius *= f.sum() / 3.0; break;
    }
  }

  // Mass and inertia, then the total mass.
  for (int b = 1; b < model.num_bodies(); ++b) {
    Body& body = model.bodies[static_cast<size_t>(b)];
    const Eigen::Vector3d& f = s[static_cast<size_t>(b)];
    const double mass_factor = options.preserve_mass_distribution ? 1.0 : std::abs(f[0] * f[1] * f[2]);
    body.inertia = ScaleInertia(body.inertia, body.mass, f, mass_factor);
    body.mass *= mass_factor;
  }
  if (options.final_mass > 0) {
    double total = 0;
    for (int b = 1; b < model.num_bodies(); ++b) total += model.bodies[static_cast<size_t>(b)].mass;
    if (total > 0) {
      const double factor = options.final_mass / total;
      for (int b = 1; b < model.num_bodies(); ++b) {
        model.bodies[static_cast<size_t>(b)].mass *= factor;
        model.bodies[static_cast<size_t>(b)].inertia *= factor;
      }
    }
  }

  // Muscles and ligaments follow their paths' change of length.
  const Eigen::VectorXd after = ScaledPathLengths(model);
  Eigen::Index k = 0;
  auto rescale = [&](std::initializer_list<double*> lengths) {  // path k's new length over its old, unless it had none
    const double L0 = before[k], ratio = after[k] / L0;
    ++k;
    if (L0 > 0)
      for (double* l : lengths) *l *= ratio;
  };
  for (Muscle& m : model.muscles) rescale({&m.optimal_fiber_length, &m.tendon_slack_length});
  for (OtherForce& f : model.other_forces) {
    if (f.type != PassiveForceType::kLigament || f.path.points.empty()) continue;
    if (f.resting_length) rescale({&*f.resting_length});
    else ++k;
  }
  return model;
}

}  // namespace msk
