#include "msk/io/osim_file.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <regex>
#include <tuple>

#include "msk/core/error.hpp"
#include "msk/model/kinematics.hpp"
#include "support/paths.hpp"

namespace {

msk::ParseError OsimErrorOf(const std::string& text) {
  try {
    msk::ParseOsim("bad.osim", text);
  } catch (const msk::ParseError& e) {
    return e;
  }
  FAIL("expected a ParseError");
  return msk::ParseError("", "");
}

// A minimal model: one body on a pin joint; `joint_parent`, `function` and `extra` vary.
std::string MiniModel(const std::string& joint_parent, const std::string& function, const std::string& extra = "") {
  return std::string(
             "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<Model name=\"mini\">\n"
             "<BodySet><objects><Body name=\"link\"><mass>1</mass><mass_center>0 0 0</mass_center>"
             "<inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>\n"
             "<JointSet><objects>\n<CustomJoint name=\"j\">\n<socket_parent_frame>") +
         joint_parent +
         "</socket_parent_frame>\n<socket_child_frame>/bodyset/link</socket_child_frame>\n"
         "<coordinates><Coordinate name=\"q\"><default_value>0</default_value></Coordinate></coordinates>\n"
         "<SpatialTransform>\n"
         "<TransformAxis name=\"rotation1\"><coordinates>q</coordinates><axis>0 0 1</axis>" +
         function +
         "</TransformAxis>\n"
         "<TransformAxis name=\"rotation2\"><coordinates></coordinates><axis>1 0 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>\n"
         "<TransformAxis name=\"rotation3\"><coordinates></coordinates><axis>0 1 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>\n"
         "<TransformAxis name=\"translation1\"><coordinates></coordinates><axis>1 0 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>\n"
         "<TransformAxis name=\"translation2\"><coordinates></coordinates><axis>0 1 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>\n"
         "<TransformAxis name=\"translation3\"><coordinates></coordinates><axis>0 0 1</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>\n"
         "</SpatialTransform>\n</CustomJoint>\n</objects></JointSet>\n" +
         extra + "</Model>\n</OpenSimDocument>\n";
}

const std::string kLinear = "<LinearFunction name=\"function\"><coefficients>1 0</coefficients></LinearFunction>";

}  // namespace

TEST_CASE("osim: MoBL-ARMS 4.1 reads with the inventory of models_info.md") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  CHECK(m.name == "Right");
  CHECK(m.num_bodies() == 13);  // 12 + ground
  CHECK(m.joints.size() == 12);
  CHECK(m.num_coordinates() == 26);
  CHECK(m.couplers.size() == 13);
  CHECK(m.markers.size() == 10);
  CHECK(m.muscles.size() == 50);
  CHECK(m.wrap_objects.size() == 87);
  CHECK(m.other_forces.size() == 4);  // ligaments
  for (const msk::OtherForce& f : m.other_forces) CHECK(f.type == msk::PassiveForceType::kLigament);
  CHECK(m.other_forces[0].resting_length.value_or(0) == Approx(0.0448));  // s_glenohum
  CHECK(m.other_forces[0].properties.count("resting_length") == 0);
  REQUIRE(m.coordinate_limit_forces.size() == 14);
  // In SI: the file's limits are per degree on rotational coordinates.
  for (const msk::CoordinateLimitForce& c : m.coordinate_limit_forces) {
    CHECK(c.coordinate >= 0);
    CHECK(c.q_lower <= c.q_upper);
    CHECK(std::abs(c.q_upper) < 2 * M_PI);
  }
  CHECK(m.IndependentCoordinates().size() == 13);
  CHECK(m.gravity.y() == Approx(-9.80665));
  const auto& hum = m.bodies[m.GetBody("humerus")];
  CHECK(hum.mass == Approx(1.99757));
  CHECK(hum.inertia(0, 1) == Approx(-0.00034741).epsilon(1e-12));
  CHECK(m.coordinates[m.GetCoordinate("deviation")].motion_type == msk::MotionType::kCoupled);
  CHECK(m.coordinates[m.GetCoordinate("elbow_flexion")].motion_type == msk::MotionType::kRotational);
  CHECK(m.coordinates[m.GetCoordinate("t_y")].motion_type == msk::MotionType::kTranslational);
  CHECK(m.coordinates[m.GetCoordinate("r_y")].default_value == Approx(-1.57079633));
  const auto& delt1 = m.muscles[m.GetMuscle("DELT1")];
  CHECK(delt1.max_isometric_force == Approx(1218.9));
  CHECK(delt1.millard_curves.active_force_length.present);
  CHECK(delt1.millard_curves.active_force_length.get(msk::ActiveForceLengthProperty::kTransitionNormFiberLength, 0) == Approx(0.728));
  CHECK(!delt1.settings.has(msk::MuscleProperty::kFiberDamping));  // MoBL-ARMS leaves it out (OpenSim's 0.1 applies)
  CHECK(delt1.curves.empty());  // the four curve elements fully typed: nothing left by tag
  int moving = 0, conditional = 0;
  for (const auto& mu : m.muscles)
    for (const auto& p : mu.path.points) {
      moving += p.type == msk::PathPointType::kMoving;
      conditional += p.type == msk::PathPointType::kConditional;
    }
  CHECK(moving == 23);
  CHECK(conditional == 11);
}

TEST_CASE("osim: arm26 reads (weld + two custom joints, six Thelen muscles)") {
  const msk::Model m = msk::ReadOsim(test::ProjectPath("models/arm26/arm26.osim"));
  CHECK(m.num_bodies() == 4);
  CHECK(m.num_coordinates() == 2);
  CHECK(m.muscles.size() == 6);
  CHECK(m.muscles[0].model == msk::MuscleModel::kThelen2003);
  CHECK(m.joints[0].type == msk::JointType::kWeld);
  CHECK(m.joints[0].X_PF.translation().y() == Approx(0.8));
}

TEST_CASE("osim: a minimal model with each function type reads") {
  for (const std::string& f :
       {kLinear, std::string("<SimmSpline name=\"function\"><x>-1 0 1</x><y>-2 0 2</y></SimmSpline>"),
        std::string("<PolynomialFunction name=\"function\"><coefficients>2 0</coefficients></PolynomialFunction>"),
        std::string("<NaturalCubicSpline name=\"function\"><x>-1 0 1</x><y>-2 0 2</y></NaturalCubicSpline>"),
        std::string("<PiecewiseLinearFunction name=\"function\"><x>-1 1</x><y>-2 2</y></PiecewiseLinearFunction>"),
        std::string("<MultiplierFunction name=\"function\"><function><LinearFunction><coefficients>1 0</coefficients>"
                    "</LinearFunction></function><scale>2</scale></MultiplierFunction>")}) {
    INFO(f);
    const msk::Model m = msk::ParseOsim("mini.osim", MiniModel("/ground", f));
    CHECK(m.joints[0].axes[0].function.Value(0.5) == Approx(f == kLinear ? 0.5 : 1.0));
  }
}

TEST_CASE("osim: malformed models name the element and line") {
  const auto missing = OsimErrorOf(MiniModel("/bodyset/forearm", kLinear));
  CHECK(missing.line() == 7);
  CHECK_THAT(missing.what(), Catch::Contains("no body '/bodyset/forearm'") && Catch::Contains("bodies are: ground, link"));
  const auto func = OsimErrorOf(MiniModel("/ground", "<StepFunction name=\"function\"><x>0</x></StepFunction>"));
  CHECK(func.line() == 11);
  CHECK_THAT(func.what(), Catch::Contains("unknown function type <StepFunction>"));
  const auto stray = OsimErrorOf(MiniModel("/ground", kLinear + "<Foo/>"));
  CHECK(stray.line() == 11);
  CHECK_THAT(stray.what(), Catch::Contains("more than one function"));
  const auto joint = OsimErrorOf(std::regex_replace(MiniModel("/ground", kLinear), std::regex("CustomJoint"), "EllipsoidJoint"));
  CHECK(joint.line() == 6);
  CHECK_THAT(joint.what(), Catch::Contains("unsupported joint type <EllipsoidJoint>"));
  const auto force = OsimErrorOf(MiniModel("/ground", kLinear, "<ForceSet><objects><ExpressionBasedBushingForce name=\"b\"/></objects></ForceSet>\n"));
  CHECK(force.line() == 20);
  CHECK_THAT(force.what(), Catch::Contains("unsupported force <ExpressionBasedBushingForce>"));
  const auto xml = OsimErrorOf("<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<Model>\n</OpenSimDocument>\n");
  CHECK_THAT(xml.what(), Catch::Contains("malformed XML"));
  CHECK(xml.line() > 0);
  CHECK_THAT(OsimErrorOf("").what(), Catch::Contains("empty model file"));
  CHECK_THAT(OsimErrorOf(std::string("\x89PNG\r\n\x1a\n", 8)).what(), Catch::Contains("malformed XML"));
  const auto elem = OsimErrorOf(MiniModel("/ground", kLinear, "<SomethingNew/>\n"));
  CHECK_THAT(elem.what(), Catch::Contains("unsupported model element <SomethingNew>"));
  CHECK(elem.line() == 20);
}

TEST_CASE("osim: coordinate motion types follow OpenSim 4's CustomJoint rule") {
  // A unit-slope LinearFunction on a rotation axis makes it Rotational even when translations
  // are splines of it (the gait models' knee); slope −1 counts too; splines alone make it Coupled.
  const std::string spline = "<SimmSpline name=\"function\"><x>-1 0 1</x><y>-0.1 0 0.2</y></SimmSpline>";
  auto with_translation = [&](const std::string& rotation_function, const std::string& translation_function) {
    std::string text = MiniModel("/ground", rotation_function);
    const std::string t1 = "<TransformAxis name=\"translation1\"><coordinates></coordinates><axis>1 0 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>";
    text.replace(text.find(t1), t1.size(), "<TransformAxis name=\"translation1\"><coordinates>q</coordinates><axis>1 0 0</axis>" + translation_function + "</TransformAxis>");
    return msk::ParseOsim("mini.osim", text).coordinates[0].motion_type;
  };
  CHECK(with_translation(kLinear, spline) == msk::MotionType::kRotational);
  CHECK(with_translation("<LinearFunction name=\"function\"><coefficients>-1 0.3</coefficients></LinearFunction>", spline) == msk::MotionType::kRotational);
  CHECK(with_translation(spline, kLinear) == msk::MotionType::kTranslational);
  CHECK(with_translation(spline, spline) == msk::MotionType::kCoupled);
  CHECK(with_translation("<LinearFunction name=\"function\"><coefficients>2 0</coefficients></LinearFunction>", spline) == msk::MotionType::kCoupled);
  // The shared models, as OpenSim 4.6 reports them (Coordinate::getMotionType).
  const msk::Model gait = msk::ReadOsim(test::ReferencePath("reference/opensim-models/gait10dof18musc/subject01.osim"));
  CHECK(gait.coordinates[gait.GetCoordinate("knee_angle_r")].motion_type == msk::MotionType::kRotational);
  CHECK(gait.coordinates[gait.GetCoordinate("pelvis_tx")].motion_type == msk::MotionType::kTranslational);
  const msk::Model raj = msk::ReadOsim(test::ReferencePath("reference/opensim-models/rajagopal2016/Rajagopal2016.osim"));
  CHECK(raj.coordinates[raj.GetCoordinate("knee_angle_r_beta")].motion_type == msk::MotionType::kCoupled);
  CHECK(raj.coordinates[raj.GetCoordinate("knee_angle_r")].motion_type == msk::MotionType::kRotational);
  CHECK(raj.coordinates[raj.GetCoordinate("pelvis_tz")].motion_type == msk::MotionType::kTranslational);
  const msk::Model mobl = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  CHECK(mobl.coordinates[mobl.GetCoordinate("deviation")].motion_type == msk::MotionType::kCoupled);
  CHECK(mobl.coordinates[mobl.GetCoordinate("elbow_flexion")].motion_type == msk::MotionType::kRotational);
}

TEST_CASE("osim: actuators, default-valued curves, empty optional properties and the other joint types read") {
  const msk::Model raj = msk::ReadOsim(test::ReferencePath("reference/opensim-models/rajagopal2016/Rajagopal2016.osim"));
  CHECK(raj.muscles.size() == 80);
  CHECK(raj.actuators.size() == 17);
  const msk::Model gait = msk::ReadOsim(test::ReferencePath("reference/opensim-models/gait10dof18musc/osim46/subject01_with_reserves.osim"));
  REQUIRE(gait.actuators.size() == 10);
  int point = 0, torque = 0, coordinate = 0;
  for (const auto& a : gait.actuators) {
    point += a.type == msk::ActuatorType::kPoint;
    torque += a.type == msk::ActuatorType::kTorque;
    coordinate += a.type == msk::ActuatorType::kCoordinate;
  }
  CHECK((point == 2 && torque == 1 && coordinate == 7));
  // An actuator's fields: FY of the reserve set (point in pelvis, direction in ground, 2 N).
  for (const auto& a : gait.actuators)
    if (a.name == "FY") {
      CHECK(a.body == gait.GetBody("pelvis"));
      CHECK(a.point.isApprox(Eigen::Vector3d(-0.034, 0, 0)));
      CHECK(a.direction.isApprox(Eigen::Vector3d::UnitY()));
      CHECK((a.force_is_global && !a.point_is_global));
      CHECK(a.optimal_force == 2);
      CHECK(std::isinf(a.max_control));
    }
  // Joints that are special cases of CustomJoint: Free (6), Planar (rz, tx, ty), Ball (3).
  for (const auto& [tag, n] : {std::pair<std::string, int>{"FreeJoint", 6}, {"PlanarJoint", 3}, {"BallJoint", 3}}) {
    std::string coords;
    for (int k = 0; k < n; ++k) coords += "<Coordinate name=\"c" + std::to_string(k) + "\"/>";
    const std::string text = "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\"><Model name=\"m\">"
                             "<BodySet><objects><Body name=\"b\"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>"
                             "<JointSet><objects><" + tag + " name=\"j\"><socket_parent_frame>/ground</socket_parent_frame>"
                             "<socket_child_frame>/bodyset/b</socket_child_frame><coordinates>" + coords +
                             "</coordinates></" + tag + "></objects></JointSet></Model></OpenSimDocument>\n";
    INFO(tag);
    const msk::Model m = msk::ParseOsim("j.osim", text);
    REQUIRE(m.num_coordinates() == n);
    if (tag == "PlanarJoint") {
      CHECK(m.coordinates[0].motion_type == msk::MotionType::kRotational);
      CHECK(m.coordinates[1].motion_type == msk::MotionType::kTranslational);
      CHECK(m.joints[0].axes[0].axis.isApprox(Eigen::Vector3d::UnitZ()));
      CHECK(m.joints[0].axes[4].coordinate == 2);
    }
    if (tag == "FreeJoint") CHECK(m.coordinates[5].motion_type == msk::MotionType::kTranslational);
  }
  // A force the analyses cannot use is an error naming it; a contact force is skipped, noted.
  const auto bad = OsimErrorOf(MiniModel("/ground", kLinear, "<ForceSet><objects><ExpressionBasedCoordinateForce name=\"e\"/></objects></ForceSet>\n"));
  CHECK_THAT(bad.what(), Catch::Contains("unsupported force <ExpressionBasedCoordinateForce>"));
  const msk::Model contact = msk::ParseOsim("c.osim", MiniModel("/ground", kLinear, "<ForceSet><objects><HuntCrossleyForce name=\"foot\"/></objects></ForceSet>\n"));
  REQUIRE(contact.warnings.size() == 1);
  CHECK_THAT(contact.warnings[0], Catch::Contains("HuntCrossleyForce> 'foot' skipped"));
}

TEST_CASE("osim: an OpenSim 3.x document (joints inside bodies, <body> sockets) reads to the same kinematics as its 4.x form") {
  // The same two-link model in both layouts: a pin at an offset in the parent and in the child,
  // a marker, a muscle with a fixed and a conditional point.
  const std::string v4 =
      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\"><Model name=\"m\">"
      "<BodySet><objects><Body name=\"a\"><mass>2</mass><mass_center>0 -0.1 0</mass_center><inertia>0.1 0.1 0.1 0 0 0</inertia></Body>"
      "<Body name=\"b\"><mass>1</mass><inertia>0.05 0.05 0.05 0 0 0</inertia></Body></objects></BodySet>"
      "<JointSet><objects>"
      "<PinJoint name=\"ja\"><socket_parent_frame>ground_offset</socket_parent_frame><socket_child_frame>a_offset</socket_child_frame>"
      "<coordinates><Coordinate name=\"qa\"><default_value>0.3</default_value></Coordinate></coordinates>"
      "<frames><PhysicalOffsetFrame name=\"ground_offset\"><socket_parent>/ground</socket_parent><translation>0 1 0</translation><orientation>0.1 0 0</orientation></PhysicalOffsetFrame>"
      "<PhysicalOffsetFrame name=\"a_offset\"><socket_parent>/bodyset/a</socket_parent><translation>0 0.05 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame></frames></PinJoint>"
      "<CustomJoint name=\"jb\"><socket_parent_frame>a_offset2</socket_parent_frame><socket_child_frame>b_offset</socket_child_frame>"
      "<coordinates><Coordinate name=\"qb\"><default_value>-0.4</default_value></Coordinate></coordinates>"
      "<frames><PhysicalOffsetFrame name=\"a_offset2\"><socket_parent>/bodyset/a</socket_parent><translation>0 -0.3 0</translation><orientation>0 0 0.2</orientation></PhysicalOffsetFrame>"
      "<PhysicalOffsetFrame name=\"b_offset\"><socket_parent>/bodyset/b</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame></frames>"
      "<SpatialTransform>"
      "<TransformAxis name=\"rotation1\"><coordinates>qb</coordinates><axis>0 0 1</axis><LinearFunction name=\"function\"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>"
      "<TransformAxis name=\"rotation2\"><coordinates/><axis>1 0 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>"
      "<TransformAxis name=\"rotation3\"><coordinates/><axis>0 1 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>"
      "<TransformAxis name=\"translation1\"><coordinates>qb</coordinates><axis>1 0 0</axis><SimmSpline name=\"function\"><x>-1 0 1</x><y>-0.01 0 0.02</y></SimmSpline></TransformAxis>"
      "<TransformAxis name=\"translation2\"><coordinates/><axis>0 1 0</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>"
      "<TransformAxis name=\"translation3\"><coordinates/><axis>0 0 1</axis><Constant name=\"function\"><value>0</value></Constant></TransformAxis>"
      "</SpatialTransform></CustomJoint></objects></JointSet>"
      "<MarkerSet><objects><Marker name=\"tip\"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>0 -0.25 0.01</location></Marker></objects></MarkerSet>"
      "</Model></OpenSimDocument>\n";
  const std::string v3 =
      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\"><Model name=\"m\">"
      "<BodySet><objects>"
      "<Body name=\"ground\"><mass>0</mass><Joint/><VisibleObject/><WrapObjectSet><objects/></WrapObjectSet></Body>"
      "<Body name=\"a\"><mass>2</mass><mass_center>0 -0.1 0</mass_center><inertia_xx>0.1</inertia_xx><inertia_yy>0.1</inertia_yy><inertia_zz>0.1</inertia_zz>"
      "<Joint><PinJoint name=\"ja\"><parent_body>ground</parent_body><location_in_parent>0 1 0</location_in_parent><orientation_in_parent>0.1 0 0</orientation_in_parent>"
      "<location>0 0.05 0</location><orientation>0 0 0</orientation>"
      "<CoordinateSet><objects><Coordinate name=\"qa\"><motion_type>rotational</motion_type><default_value>0.3</default_value></Coordinate></objects><groups/></CoordinateSet>"
      "<reverse>false</reverse></PinJoint></Joint></Body>"
      "<Body name=\"b\"><mass>1</mass><inertia_xx>0.05</inertia_xx><inertia_yy>0.05</inertia_yy><inertia_zz>0.05</inertia_zz>"
      "<Joint><CustomJoint name=\"jb\"><parent_body>a</parent_body><location_in_parent>0 -0.3 0</location_in_parent><orientation_in_parent>0 0 0.2</orientation_in_parent>"
      "<location>0 0 0</location><orientation>0 0 0</orientation>"
      "<CoordinateSet><objects><Coordinate name=\"qb\"><default_value>-0.4</default_value></Coordinate></objects></CoordinateSet>"
      "<SpatialTransform>"
      "<TransformAxis name=\"rotation1\"><coordinates>qb</coordinates><axis>0 0 1</axis><function><LinearFunction><coefficients>1 0</coefficients></LinearFunction></function></TransformAxis>"
      "<TransformAxis name=\"rotation2\"><coordinates/><axis>1 0 0</axis><function><Constant><value>0</value></Constant></function></TransformAxis>"
      "<TransformAxis name=\"rotation3\"><coordinates/><axis>0 1 0</axis><function><Constant><value>0</value></Constant></function></TransformAxis>"
      "<TransformAxis name=\"translation1\"><coordinates>qb</coordinates><axis>1 0 0</axis><function><SimmSpline><x>-1 0 1</x><y>-0.01 0 0.02</y></SimmSpline></function></TransformAxis>"
      "<TransformAxis name=\"translation2\"><coordinates/><axis>0 1 0</axis><function><Constant><value>0</value></Constant></function></TransformAxis>"
      "<TransformAxis name=\"translation3\"><coordinates/><axis>0 0 1</axis><function><Constant><value>0</value></Constant></function></TransformAxis>"
      "</SpatialTransform></CustomJoint></Joint></Body>"
      "</objects></BodySet>"
      "<MarkerSet><objects><Marker name=\"tip\"><body>b</body><location>0 -0.25 0.01</location><fixed>false</fixed></Marker></objects></MarkerSet>"
      "</Model></OpenSimDocument>\n";
  const msk::Model a = msk::ParseOsim("v4.osim", v4), b = msk::ParseOsim("v3.osim", v3);
  REQUIRE(a.num_bodies() == b.num_bodies());
  REQUIRE(a.num_coordinates() == b.num_coordinates());
  CHECK(b.coordinates[1].motion_type == msk::MotionType::kRotational);  // qb: rotation + spline translation
  msk::KinematicsWorkspace ka(a), kb(b);
  Eigen::Matrix3Xd pa(3, 1), pb(3, 1);
  for (const double qa : {0.3, -1.0})
    for (const double qb : {-0.4, 0.7}) {
      Eigen::VectorXd q(2);
      q << qa, qb;
      msk::CalcBodyPoses(a, ka, q);
      msk::CalcBodyPoses(b, kb, q);
      msk::CalcMarkerPositions(a, ka, pa);
      msk::CalcMarkerPositions(b, kb, pb);
      CHECK((pa - pb).cwiseAbs().maxCoeff() < 1e-15);
      CHECK(pa.norm() > 0.3);  // not at the origin: the offsets are in play
    }
  CHECK(b.bodies[static_cast<size_t>(b.GetBody("a"))].mass_center.isApprox(Eigen::Vector3d(0, -0.1, 0)));
}

TEST_CASE("osim: a wrap quadrant is read once into axis and sign, and one OpenSim does not know is refused at its line") {
  std::string text = test::ReadText(test::ProjectPath("models/arm26/arm26.osim"));
  // The first quadrant in the file and the wrap object it belongs to.
  const size_t at = text.find("<quadrant>");
  REQUIRE(at != std::string::npos);
  const size_t value = at + std::string("<quadrant>").size(), end = text.find("</quadrant>", at);
  const size_t name_at = text.rfind("name=\"", at) + 6;
  const std::string wrap = text.substr(name_at, text.find('"', name_at) - name_at);
  for (const auto& [quadrant, axis, sign] : {std::tuple<const char*, int, int>{"-y", 1, -1}, {"Z", 2, 1}, {"+x", 0, 1}, {"x", 0, 1}, {"all", -1, 0}}) {
    std::string t = text;
    t.replace(value, end - value, quadrant);
    const msk::Model m = msk::ParseOsim("arm26.osim", t);
    INFO(wrap << " with quadrant " << quadrant);
    bool found = false;
    for (const msk::WrapObject& w : m.wrap_objects) {
      if (w.name != wrap) continue;
      found = true;
      CHECK(w.quadrant.axis == axis);
      CHECK(w.quadrant.sign == sign);
    }
    CHECK(found);
  }
  text.replace(value, end - value, "Un-y");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const msk::ParseError e = OsimErrorOf(text);
  CHECK_THAT(e.what(), Catch::Contains("'" + wrap + "': quadrant 'Un-y' is not all, x, +x, -x"));
  CHECK(e.line() > 0);
  CHECK(e.line() <= line);  // the wrap object's element, which holds the quadrant
}

TEST_CASE(
    "osim: a CoordinateLimitForce is read in SI, per degree on a rotational coordinate, and one without its coordinate is refused at its line") {
  const std::string force =
      "<ForceSet><objects>\n<CoordinateLimitForce name=\"limit\"><coordinate>q</coordinate><upper_stiffness>20</upper_stiffness>"
      "<upper_limit>90</upper_limit><lower_stiffness>10</lower_stiffness><lower_limit>-45</lower_limit><damping>0.5</damping>"
      "<transition>2</transition></CoordinateLimitForce>\n</objects></ForceSet>\n";
  const msk::Model m = msk::ParseOsim("mini.osim", MiniModel("/ground", kLinear, force));
  REQUIRE(m.coordinate_limit_forces.size() == 1);
  const msk::CoordinateLimitForce& c = m.coordinate_limit_forces[0];
  CHECK(c.q_upper == Approx(M_PI / 2));
  CHECK(c.q_lower == Approx(-M_PI / 4));
  CHECK(c.k_upper == Approx(20 * 180 / M_PI));  // per degree in the file: N m/deg
  CHECK(c.damping == Approx(0.5 * 180 / M_PI));
  CHECK(c.transition == Approx(2 * M_PI / 180));
  CHECK(m.other_forces.empty());
  std::string bad = MiniModel("/ground", kLinear, force);
  bad.replace(bad.find("<coordinate>q</coordinate>"), 26, "<coordinate>knee</coordinate>");
  const msk::ParseError e = OsimErrorOf(bad);
  CHECK_THAT(e.what(), Catch::Contains("no coordinate 'knee'"));
  CHECK(e.line() ==
        1 + static_cast<int>(std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(bad.find("<CoordinateLimitForce")), '\n')));
}
