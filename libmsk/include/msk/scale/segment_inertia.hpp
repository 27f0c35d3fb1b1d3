#pragma once
/// @file
/// Segment mass properties from body mass and segment length (docs/scaling.md §4): de Leva
/// (1996) "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters", J Biomech 29(9),
/// Table 4: mass as a fraction of body mass, the mass centre as a fraction of the segment's
/// length from its proximal end, and radii of gyration (sagittal, transverse, longitudinal) as
/// fractions of its length.

#include <Eigen/Core>
#include <string>

namespace msk {

enum class Sex { kMale, kFemale };

struct SegmentFractions {
  double mass;                                  ///< of body mass
  double mass_center;                           ///< of the length, from the proximal end
  double r_sagittal, r_transverse, r_longitudinal;  ///< radii of gyration about the mass centre, of the length
};

/// de Leva's upper arm (shoulder to elbow joint centre), forearm (elbow to wrist joint centre)
/// and hand (wrist joint centre to the third metacarpale). Throws std::invalid_argument for
/// another segment name.
SegmentFractions DeLevaSegment(const std::string& segment, Sex sex);

struct SegmentMass {
  double mass = 0;
  Eigen::Vector3d mass_center{0, 0, 0};               ///< in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the mass centre, in the body frame
};

/// The segment between `proximal` and `distal` (points in the body's frame): mass f.mass·M, its
/// centre on the line between them, principal inertias m·(r·L)² about the sagittal axis
/// (`mediolateral`, made normal to the segment), the transverse axis (normal to both) and the
/// segment's own axis.
SegmentMass SegmentMassProperties(const SegmentFractions& f, double body_mass, const Eigen::Vector3d& proximal, const Eigen::Vector3d& distal,
                                  const Eigen::Vector3d& mediolateral = Eigen::Vector3d::UnitZ());

}  // namespace msk
