// Round trip of every model the tests load: read → WriteOsim → read gives the same model (its
// structure, parameters, kinematics and path lengths), and writing the re-read model gives the
// same text again.

#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "msk/core/error.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/path/moment_arm.hpp"
#include "msk/scale/model_scaling.hpp"
#include "support/model_comparison.hpp"
#include "support/paths.hpp"

namespace {

const char* kModels[] = {
    "models/mobl_arms/MOBL_ARMS_41.osim",
    "models/arm26/arm26.osim",
    "reference/opensim-4.6/mobl/inputs/mobl41_thoraxwelded.osim",
    "reference/opensim-models/gait10dof18musc/subject01.osim",
    "reference/opensim-models/gait10dof18musc/osim46/subject01_with_reserves.osim",
    "reference/opensim-models/rajagopal2016/Rajagopal2016.osim",
};

void RequireSameDescription(const msk::Model& a, const msk::Model& b) {
  REQUIRE(a.name == b.name);
  REQUIRE(a.gravity == b.gravity);
  REQUIRE(a.num_bodies() == b.num_bodies());
  for (size_t k = 0; k < a.bodies.size(); ++k) {
    INFO("body " << a.bodies[k].name);
    CHECK(a.bodies[k].name == b.bodies[k].name);
    CHECK(a.bodies[k].mass == b.bodies[k].mass);
    CHECK(a.bodies[k].mass_center == b.bodies[k].mass_center);
    CHECK(a.bodies[k].inertia == b.bodies[k].inertia);
  }
  REQUIRE(a.joints.size() == b.joints.size());
  for (size_t k = 0; k < a.joints.size(); ++k) {
    INFO("joint " << a.joints[k].name);
    CHECK(a.joints[k].name == b.joints[k].name);
    CHECK(a.joints[k].type == b.joints[k].type);
    CHECK(a.joints[k].parent_body == b.joints[k].parent_body);
    CHECK(a.joints[k].child_body == b.joints[k].child_body);
    CHECK(a.joints[k].coordinates == b.joints[k].coordinates);
  }
  REQUIRE(a.num_coordinates() == b.num_coordinates());
  for (size_t k = 0; k < a.coordinates.size(); ++k) {
    const msk::Coordinate &x = a.coordinates[k], &y = b.coordinates[k];
    INFO("coordinate " << x.name);
    CHECK(x.name == y.name);
    CHECK(x.motion_type == y.motion_type);
    CHECK(x.default_value == y.default_value);
    CHECK(x.range_min == y.range_min);
    CHECK(x.range_max == y.range_max);
    CHECK(x.locked == y.locked);
    CHECK(x.clamped == y.clamped);
    CHECK(x.coupler == y.coupler);
  }
  REQUIRE(a.couplers.size() == b.couplers.size());
  REQUIRE(a.markers.size() == b.markers.size());
  for (size_t k = 0; k < a.markers.size(); ++k) {
    CHECK(a.markers[k].name == b.markers[k].name);
    CHECK(a.markers[k].body == b.markers[k].body);
    CHECK(a.markers[k].location == b.markers[k].location);
    CHECK(a.markers[k].fixed == b.markers[k].fixed);
  }
  REQUIRE(a.wrap_objects.size() == b.wrap_objects.size());
  for (size_t k = 0; k < a.wrap_objects.size(); ++k) {
    const msk::WrapObject &x = a.wrap_objects[k], &y = b.wrap_objects[k];
    INFO("wrap object " << x.name);
    CHECK(x.name == y.name);
    CHECK(x.body == y.body);
    CHECK(x.shape == y.shape);
    CHECK(x.quadrant.axis == y.quadrant.axis);
    CHECK(x.quadrant.sign == y.quadrant.sign);
    CHECK(x.active == y.active);
    CHECK(x.radius == y.radius);
    CHECK(x.length == y.length);
    CHECK(x.dimensions == y.dimensions);
    CHECK((x.X_BW.matrix() - y.X_BW.matrix()).cwiseAbs().maxCoeff() < 1e-15);
  }
  REQUIRE(a.muscles.size() == b.muscles.size());
  for (size_t k = 0; k < a.muscles.size(); ++k) {
    const msk::Muscle &x = a.muscles[k], &y = b.muscles[k];
    INFO("muscle " << x.name);
    CHECK(x.name == y.name);
    CHECK(x.model == y.model);
    CHECK(x.max_isometric_force == y.max_isometric_force);
    CHECK(x.optimal_fiber_length == y.optimal_fiber_length);
    CHECK(x.tendon_slack_length == y.tendon_slack_length);
    CHECK(x.pennation_angle_at_optimal == y.pennation_angle_at_optimal);
    CHECK(x.max_contraction_velocity == y.max_contraction_velocity);
    CHECK(x.ignore_tendon_compliance == y.ignore_tendon_compliance);
    CHECK(x.applies_force == y.applies_force);
    CHECK(x.properties == y.properties);
    CHECK(x.text == y.text);
    CHECK(x.curves == y.curves);
    CHECK(x.settings == y.settings);
    CHECK(x.millard_curves == y.millard_curves);
    CHECK(x.path.points.size() == y.path.points.size());
    CHECK(x.path.wraps.size() == y.path.wraps.size());
  }
  REQUIRE(a.actuators.size() == b.actuators.size());
  for (size_t k = 0; k < a.actuators.size(); ++k) {
    const msk::Actuator &x = a.actuators[k], &y = b.actuators[k];
    INFO("actuator " << x.name);
    CHECK(x.name == y.name);
    CHECK(x.type == y.type);
    CHECK(x.optimal_force == y.optimal_force);
    CHECK(x.min_control == y.min_control);
    CHECK(x.max_control == y.max_control);
    CHECK(x.coordinate == y.coordinate);
  }
  REQUIRE(a.coordinate_limit_forces.size() == b.coordinate_limit_forces.size());
  for (size_t k = 0; k < a.coordinate_limit_forces.size(); ++k) {
    const msk::CoordinateLimitForce &x = a.coordinate_limit_forces[k], &y = b.coordinate_limit_forces[k];
    INFO("limit force " << x.name);
    CHECK(x.coordinate == y.coordinate);
    for (const auto& [u, v] : {std::pair{x.q_upper, y.q_upper}, {x.q_lower, y.q_lower}, {x.k_upper, y.k_upper}, {x.k_lower, y.k_lower},
                               {x.damping, y.damping}, {x.transition, y.transition}})
      CHECK(std::abs(u - v) <= 1e-15 * std::max(1.0, std::abs(u)));
  }
  REQUIRE(a.other_forces.size() == b.other_forces.size());
  for (size_t k = 0; k < a.other_forces.size(); ++k) {
    CHECK(a.other_forces[k].name == b.other_forces[k].name);
    CHECK(a.other_forces[k].resting_length == b.other_forces[k].resting_length);
    CHECK(a.other_forces[k].properties == b.other_forces[k].properties);
    CHECK(a.other_forces[k].text == b.other_forces[k].text);
  }
}

}  // namespace

TEST_CASE("WriteOsim: read, write, read gives the same model on every model the tests load") {
  for (const char* file : kModels) {
    INFO(file);
    const std::string path = test::ReferencePath(file);
    const msk::Model a = msk::ReadOsim(path);
    const std::string text = msk::FormatOsim(a);
    const msk::Model b = msk::ParseOsim(path, text);
    RequireSameDescription(a, b);
    // Idempotent after one round: the re-read model writes the same document.
    CHECK(msk::FormatOsim(b) == text);

    // Same kinematics, markers and path lengths (OpenSim's convention) at random poses.
    const test::ModelGaps g = test::CompareModels(a, b, 5, 7);
    const double worst_pose = g.body, worst_marker = g.marker, worst_length = g.length;
    CHECK(worst_pose < 1e-14);
    CHECK(worst_marker < 1e-14);
    CHECK(worst_length < 1e-12);
  }
}

TEST_CASE("WriteOsim: the header names what the reader skipped, and a file that cannot be written is refused whole") {
  const std::string src = test::ReferencePath("models/mobl_arms/MOBL_ARMS_41.osim");
  msk::Model m = msk::ReadOsim(src);
  m.warnings.push_back("model.osim:12: <ProbeSet> ignored (not used by the analyses)");
  const std::string text = msk::FormatOsim(m);
  const size_t end = text.find("-->");
  REQUIRE(end != std::string::npos);
  CHECK(text.substr(0, end).find("<ProbeSet> ignored") != std::string::npos);
  CHECK(text.substr(0, end).find("Visual geometry") != std::string::npos);

  const std::string dir = test::ScratchDir("osim_writer");
  const std::string out = dir + "/written.osim";
  msk::WriteOsim(m, out);
  CHECK(msk::ReadOsim(out).muscles.size() == m.muscles.size());
  CHECK_THROWS_AS(msk::WriteOsim(m, dir + "/no/such/folder/x.osim"), msk::ParseError);
  CHECK_FALSE(test::FileExists(dir + "/no/such/folder/x.osim"));
}

TEST_CASE("WriteOsim: typed muscle properties and curve parameters come back, an unknown curve property with a warning") {
  // A Millard muscle setting control bounds, damping and some of each curve's parameters, one
  // Thelen muscle setting its shape factors, and a curve property OpenSim's curve does not have.
  msk::Model m = msk::ReadOsim(test::ReferencePath("models/arm26/arm26.osim"));
  REQUIRE(m.muscles.size() >= 2);
  msk::Muscle& a = m.muscles[0];
  a.model = msk::MuscleModel::kMillard2012Equilibrium;
  a.settings[msk::MuscleProperty::kMinControl] = 0.02;
  a.settings[msk::MuscleProperty::kMaxControl] = 0.9;
  a.settings[msk::MuscleProperty::kFiberDamping] = 0.05;
  a.millard_curves.active_force_length[msk::ActiveForceLengthProperty::kTransitionNormFiberLength] = 0.71;
  a.millard_curves.force_velocity[msk::ForceVelocityProperty::kIsometricSlope] = 4.5;
  a.millard_curves.fiber_force_length.present = true;  // an empty element: OpenSim's defaults
  a.millard_curves.tendon_force_length[msk::TendonForceLengthProperty::kStrainAtOneNormForce] = 0.04;
  a.curves["ActiveForceLengthCurve"]["not_a_property"] = 3;
  msk::Muscle& t = m.muscles[1];
  REQUIRE(t.model == msk::MuscleModel::kThelen2003);
  t.settings[msk::MuscleProperty::kActiveShape] = 0.4;
  t.settings[msk::MuscleProperty::kLengtheningForce] = 1.6;
  const msk::Model back = msk::ParseOsim("typed.osim", msk::FormatOsim(m));
  const msk::Muscle &a2 = back.muscles[0], &t2 = back.muscles[1];
  CHECK(a2.settings == a.settings);
  msk::MillardCurveProperties expected = a.millard_curves;
  expected.active_force_length.present = expected.force_velocity.present = expected.tendon_force_length.present = true;
  CHECK(a2.millard_curves == expected);
  CHECK(a2.settings.get(msk::MuscleProperty::kMinControl, 0) == 0.02);
  CHECK(a2.millard_curves.active_force_length.get(msk::ActiveForceLengthProperty::kTransitionNormFiberLength, 0) == 0.71);
  CHECK(!a2.millard_curves.active_force_length.has(msk::ActiveForceLengthProperty::kMinimumValue));
  CHECK(a2.curves.at("ActiveForceLengthCurve").at("not_a_property") == 3);  // kept, written back
  bool warned = false;
  for (const std::string& w : back.warnings) warned = warned || w.find("'not_a_property' is not one OpenSim's curve has") != std::string::npos;
  CHECK(warned);
  CHECK(t2.settings == t.settings);
  CHECK(t2.settings.get(msk::MuscleProperty::kActiveShape, 0) == 0.4);
  CHECK(a2.properties == a.properties);
}

TEST_CASE("WriteOsim: a BushingForce keeps its two offset frames, which scaling moves with their bodies") {
  // One body on a pin, a bushing between a frame on ground and one on the body; OpenSim's
  // layout (frames as components of the force, its sockets naming them).
  const std::string text = R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><Model name="bushed">
<BodySet><objects><Body name="link"><mass>1</mass><mass_center>0 -0.1 0</mass_center><inertia>0.01 0.01 0.01 0 0 0</inertia></Body></objects></BodySet>
<JointSet><objects><PinJoint name="pin"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/link</socket_child_frame>
<coordinates><Coordinate name="q"/></coordinates></PinJoint></objects></JointSet>
<ForceSet><objects><BushingForce name="bush">
<socket_frame1>ground_offset</socket_frame1><socket_frame2>link_offset</socket_frame2>
<rotational_stiffness>1 2 3</rotational_stiffness><translational_stiffness>10 20 30</translational_stiffness>
<rotational_damping>0 0 0</rotational_damping><translational_damping>0 0 0</translational_damping>
<frames>
<PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent><translation>0.1 0.2 0.3</translation><orientation>0 0 0.5</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="link_offset"><socket_parent>/bodyset/link</socket_parent><translation>0 -0.2 0.05</translation><orientation>0.1 0 0</orientation></PhysicalOffsetFrame>
</frames>
</BushingForce></objects></ForceSet>
</Model></OpenSimDocument>
)";
  const msk::Model m = msk::ParseOsim("bushed.osim", text);
  REQUIRE(m.other_forces.size() == 1);
  const msk::OtherForce& f = m.other_forces[0];
  CHECK(f.type == msk::PassiveForceType::kBushingForce);
  REQUIRE(f.frames.size() == 2);
  CHECK(f.frames[1].name == "link_offset");
  CHECK(f.frames[1].body == m.GetBody("link"));
  CHECK(f.frames[1].X_BF.translation().isApprox(Eigen::Vector3d(0, -0.2, 0.05)));
  CHECK(f.frames[0].X_BF.linear().isApprox(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  const std::string written = msk::FormatOsim(m);
  CHECK(written.find("BushingForce") != std::string::npos);
  CHECK(written.find("'bush' not written") == std::string::npos);
  const msk::Model back = msk::ParseOsim("written.osim", written);
  REQUIRE(back.other_forces.size() == 1);
  const msk::OtherForce& g = back.other_forces[0];
  REQUIRE(g.frames.size() == 2);
  for (size_t k = 0; k < 2; ++k) {
    CHECK(g.frames[k].name == f.frames[k].name);
    CHECK(g.frames[k].body == f.frames[k].body);
    CHECK((g.frames[k].X_BF.matrix() - f.frames[k].X_BF.matrix()).cwiseAbs().maxCoeff() < 1e-15);
  }
  CHECK(g.text == f.text);  // the sockets and stiffness vectors
  // Scaled 2, 3, 4 on the link: its frame's translation follows; ground's does not move.
  const msk::Model scaled = msk::ScaleModel(m, {{"link", Eigen::Vector3d(2, 3, 4)}});
  CHECK(scaled.other_forces[0].frames[1].X_BF.translation().isApprox(Eigen::Vector3d(0, -0.6, 0.2)));
  CHECK(scaled.other_forces[0].frames[0].X_BF.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
}
