// phri-robot: the robot side of a coupled trial (docs/requirements.md §8) — kinematics and dynamics over
// tables of joint states, admittance control simulation, and the load on the person's hand.
// Joint tables are CSV with an `id` column (as in reference/pinocchio-sawyer: q: id,<joint>...;
// v: id,v_<joint>...; a: id,a_<joint>...; xdot: id,vx,vy,vz,wx,wy,wz) or .sto/.mot with time.

#include "cli/tool.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  cli::Tool tool("phri-robot", "Robot arm kinematics, dynamics, admittance control and hand load from URDF");
  phri_robot::Inputs in;
  auto& app = tool.app();
  app.require_subcommand(1);
  auto add_robot = [&](CLI::App* sub) {
    sub->add_option("--robot", in.robot, "Robot description (.urdf)")->required();
    sub->add_option("--base", in.base, "Base link")->capture_default_str();
    sub->add_option("--tip", in.tip, "Endpoint link")->capture_default_str();
  };
  auto add_joints = [&](CLI::App* sub, bool required) {
    auto* o = sub->add_option("--joints", in.joints, "Joint positions, rad: CSV (id, <joint>...) or .sto/.mot (time, <joint>...)");
    if (required) o->required();
  };
  auto add_output = [&](CLI::App* sub, const std::string& what) { sub->add_option("-o,--output", in.output, what)->required(); };

  CLI::App* fk = app.add_subcommand("fk", "Endpoint pose per sample: px, py, pz, R00..R22 (row-major world_R_tip)");
  CLI::App* jac = app.add_subcommand("jacobian", "World-aligned endpoint Jacobian, 6 x n row-major, linear rows first");
  CLI::App* rnea = app.add_subcommand("rnea", "Joint torques M(q)a + C(q,v)v + g(q)");
  CLI::App* grav = app.add_subcommand("gravity", "Gravity torques g(q)");
  CLI::App* dls = app.add_subcommand("dls", "Damped least-squares joint velocities J^T (J J^T + lambda^2 I)^-1 xdot");
  for (CLI::App* s : {fk, jac, rnea, grav, dls}) {
    add_robot(s);
    add_joints(s, true);
    add_output(s, "Output table, same layout as --joints (.csv or .sto)");
  }
  rnea->add_option("--velocities", in.velocities, "Joint velocities (id|time, v_<joint>...)")->required();
  rnea->add_option("--accelerations", in.accelerations, "Joint accelerations (id|time, a_<joint>...)")->required();
  dls->add_option("--xdot", in.xdot, "Endpoint twists (id|time, vx, vy, vz, wx, wy, wz)")->required();
  dls->add_option("--lambda", in.lambda, "Damping")->capture_default_str();

  CLI::App* adm = app.add_subcommand("admittance", "Simulate admittance control xdot = K_a F, qdot = J* xdot (thesis eq 3.1-3.2)");
  add_robot(adm);
  add_joints(adm, false);
  adm->add_option("--initial", in.initial, "Initial joint positions, rad (or the first row of --joints)")->expected(1, 64);
  adm->add_option("--forces", in.forces, "Endpoint force profile .sto/.mot: time, fx, fy, fz [, tx, ty, tz] in the robot base frame")
      ->required();
  adm->add_option("--gain", in.gain, "K_a on forces, m/(N s)")->capture_default_str();
  adm->add_option("--angular-gain", in.angular_gain, "K_a on torques, rad/(N m s)")->capture_default_str();
  adm->add_option("--lambda", in.lambda, "DLS damping")->capture_default_str();
  adm->add_option("--dt", in.dt, "Control period, s")->capture_default_str();
  adm->add_option("--velocity-fraction", in.velocity_fraction, "Fraction of the URDF joint velocity limits allowed")->capture_default_str();
  add_output(adm, "Joint trajectory .sto (time, <joint>...), rad");
  adm->callback([&] {
    if (in.initial.empty() && in.joints.empty()) throw CLI::ValidationError("admittance", "give --initial or --joints");
  });

  CLI::App* hand = app.add_subcommand("hand-load", "The load on the hand from joint states and F/T readings, as OpenSim ExternalLoads");
  add_robot(hand);
  add_joints(hand, true);
  hand->add_option("--wrench", in.wrench, "Force-torque readings .sto/.mot: time, fx, fy, fz, tx, ty, tz in the sensor frame")->required();
  hand->add_option("--handle", in.handle, "Handle description (.json, e.g. models/sawyer/handle.json)")->required();
  hand->add_option("--body", in.body, "Body of the musculoskeletal model the load acts on")->capture_default_str();
  hand->add_option("--base-in-ground", in.base_in_ground, "Robot base pose in the model's ground: x y z roll pitch yaw (m, rad)")
      ->expected(6);
  hand->add_flag("--segment", in.segment, "Keep only the movement, from endpoint speed thresholds");
  hand->add_option("--start-speed", in.start_speed, "Movement start speed, m/s")->capture_default_str();
  hand->add_option("--end-speed", in.end_speed, "Movement end speed, m/s")->capture_default_str();
  add_output(hand, "ExternalLoads setup (.xml); the data file is written beside it (.mot)");

  return tool.Run(argc, argv, [&]() {
    using phri_robot::Kinematics;
    if (fk->parsed()) phri_robot::RunKinematics(in, Kinematics::kPose);
    else if (jac->parsed()) phri_robot::RunKinematics(in, Kinematics::kJacobian);
    else if (rnea->parsed()) phri_robot::RunKinematics(in, Kinematics::kRnea);
    else if (grav->parsed()) phri_robot::RunKinematics(in, Kinematics::kGravity);
    else if (dls->parsed()) phri_robot::RunKinematics(in, Kinematics::kDls);
    else if (adm->parsed()) tool.Info(phri_robot::RunAdmittance(in));
    else if (hand->parsed()) tool.Info(phri_robot::RunHandLoad(in));
    return cli::kExitOk;
  });
}
