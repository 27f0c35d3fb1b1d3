// phri-robot hand-load: robot joint states + force-torque readings -> the load on the person's
// hand as an OpenSim ExternalLoads setup and its data file, for msk-id.

#include <filesystem>

#include "base/core/error.hpp"
#include "base/io/atomic_file.hpp"
#include "base/io/storage_file.hpp"
#include "commands.hpp"
#include "joint_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "phri/handle/hand_load_trajectory.hpp"
#include "phri/io/handle_file.hpp"
#include "phri/io/urdf_file.hpp"
#include "trial/hand_load_files.hpp"
#include "trial/placement.hpp"

namespace phri_robot {
namespace {

phri::Transform BaseInGround(const std::vector<double>& v) {
  if (v.empty()) return phri::Transform::Identity();
  if (v.size() != 6) throw std::invalid_argument("--base-in-ground takes 6 numbers: x y z roll pitch yaw (m, rad)");
  return trial::PlacementFromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
}

}  // namespace

std::string RunHandLoad(const Inputs& in) {
  const phri::RobotModel robot = phri::ReadUrdf(in.robot, in.base, in.tip);
  const phri::HandleDescription handle = phri::ReadHandle(in.handle);
  const Samples q = ReadJointColumns(in.joints, robot, "");
  if (!q.timed) throw base::ParseError(in.joints, "robot joint states need a time column (.sto/.mot)");
  RequireIncreasingTime(q);
  const Samples w = ReadColumns(in.wrench, {"fx", "fy", "fz", "tx", "ty", "tz"});
  if (!w.timed) throw base::ParseError(in.wrench, "the wrench needs a time column (.sto/.mot)");
  RequireIncreasingTime(w);

  phri::HandLoadOptions options;
  options.X_GW = BaseInGround(in.base_in_ground);
  options.segment = in.segment;
  options.start_speed = in.start_speed;
  options.end_speed = in.end_speed;
  const phri::HandLoadTrajectory load = phri::CalcHandLoadTrajectory(robot, handle, q.keys, q.values, w.keys, w.values, options);

  const std::string setup = in.output, data = trial::HandLoadDataFileFor(setup);
  // Both files appear together or not at all.
  base::StagedOutputs out;
  trial::StageHandLoad(out, setup, in.body, trial::HandLoadTable(load.time, load.force, load.point, load.torque));
  out.Commit();
  std::string summary = std::to_string(load.time.size()) + " samples (" + std::to_string(load.time[0]) + " to " +
                        std::to_string(load.time[load.time.size() - 1]) + " s) written to " + setup + " and " + data;
  if (load.dropped_outside_wrench > 0)
    summary += "; " + std::to_string(load.dropped_outside_wrench) + " robot samples outside the wrench's time span left out";
  return summary;
}

}  // namespace phri_robot
