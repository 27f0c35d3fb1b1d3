#include "trial/hand_load_files.hpp"

#include <filesystem>

#include "msk/io/external_loads_file.hpp"
#include "msk/io/storage_file.hpp"

namespace trial {

std::string HandLoadDataFileFor(const std::string& setup_path) {
  const std::filesystem::path setup(setup_path);
  std::string stem = setup.stem().string();
  const std::string suffix = "_ExternalLoads";
  if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) stem.resize(stem.size() - suffix.size());
  return (setup.parent_path() / (stem + ".mot")).string();
}

msk::Table HandLoadTable(const Eigen::VectorXd& time, const Eigen::MatrixXd& force, const Eigen::MatrixXd& point, const Eigen::MatrixXd& torque) {
  msk::Table t;
  t.name = "hand_load";
  t.labels = {"hand_force_vx", "hand_force_vy", "hand_force_vz", "hand_force_px", "hand_force_py",
              "hand_force_pz", "hand_torque_x", "hand_torque_y", "hand_torque_z"};
  t.time = time;
  t.values.resize(time.size(), 9);
  t.values << force, point, torque;
  return t;
}

void StageHandLoad(msk::StagedOutputs& out, const std::string& setup, const std::string& body, const msk::Table& data) {
  const std::string data_path = HandLoadDataFileFor(setup);
  msk::ExternalLoads loads;
  loads.name = "hand_load";
  loads.datafile = std::filesystem::path(data_path).filename().string();
  msk::ExternalForceSpec f;
  f.name = "hand_load";
  f.applied_to_body = body;
  f.force_expressed_in_body = "ground";
  f.point_expressed_in_body = "ground";
  f.force_identifier = "hand_force_v";
  f.point_identifier = "hand_force_p";
  f.torque_identifier = "hand_torque_";
  f.data_source_name = loads.datafile;
  loads.forces.push_back(f);
  out.Stage(data_path, [data](std::ostream& o) { msk::WriteStorage(o, data); });
  out.Stage(setup, [loads](std::ostream& o) { msk::WriteExternalLoads(o, loads); });
}

}  // namespace trial
