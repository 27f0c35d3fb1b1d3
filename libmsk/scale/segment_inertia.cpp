#include "msk/scale/segment_inertia.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

namespace msk {

SegmentFractions DeLevaSegment(const std::string& segment, Sex sex) {
  // de Leva 1996, Table 4 (percent): mass, CM position, r_sag, r_trans, r_long.
  const bool male = sex == Sex::kMale;
  if (segment == "upper_arm") return male ? SegmentFractions{0.0271, 0.5772, 0.285, 0.269, 0.158} : SegmentFractions{0.0255, 0.5754, 0.278, 0.260, 0.148};
  if (segment == "forearm") return male ? SegmentFractions{0.0162, 0.4574, 0.276, 0.265, 0.121} : SegmentFractions{0.0138, 0.4559, 0.261, 0.257, 0.094};
  if (segment == "hand") return male ? SegmentFractions{0.0061, 0.7900, 0.628, 0.513, 0.401} : SegmentFractions{0.0056, 0.7474, 0.531, 0.454, 0.335};
  throw std::invalid_argument("no de Leva segment '" + segment + "'; segments are upper_arm, forearm, hand");
}

SegmentMass SegmentMassProperties(const SegmentFractions& f, double body_mass, const Eigen::Vector3d& proximal, const Eigen::Vector3d& distal,
                                  const Eigen::Vector3d& mediolateral) {
  if (!(body_mass > 0)) throw std::invalid_argument("body mass must be positive");
  const Eigen::Vector3d axis = distal - proximal;
  const double L = axis.norm();
  if (!(L > 0)) throw std::invalid_argument("a segment needs distinct proximal and distal points");
  const Eigen::Vector3d u = axis / L;
  Eigen::Vector3d ml = mediolateral - mediolateral.dot(u) * u;
  if (!(ml.norm() > 1e-6)) throw std::invalid_argument("the mediolateral axis is along the segment");
  ml.normalize();
  const Eigen::Vector3d ap = u.cross(ml);
  SegmentMass s;
  s.mass = f.mass * body_mass;
  s.mass_center = proximal + f.mass_center * axis;
  auto I = [&](double r) { return s.mass * (r * L) * (r * L); };
  s.inertia = I(f.r_sagittal) * ml * ml.transpose() + I(f.r_transverse) * ap * ap.transpose() + I(f.r_longitudinal) * u * u.transpose();
  return s;
}

}  // namespace msk
