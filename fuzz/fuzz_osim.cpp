// OpenSim models: parse, then run the kinematics and path lengths at the default pose, so a
// model the reader accepts is also one the algorithms can take.
#include "fuzz_input.hpp"
#include "msk/core/error.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/path/moment_arm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const msk::Model m = msk::ParseOsim("fuzz.osim", fuzz::Text(data, size));
    msk::KinematicsWorkspace ws(m);
    const Eigen::VectorXd q = m.DefaultCoordinates();
    msk::CalcBodyPoses(m, ws, q);
    Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(m.markers.size()));
    msk::CalcMarkerPositions(m, ws, p);
    std::vector<const msk::PathDescription*> paths;
    for (const auto& mu : m.muscles) paths.push_back(&mu.path);
    msk::PathWorkspace pws(m);
    Eigen::VectorXd L(static_cast<Eigen::Index>(paths.size()));
    msk::CalcPathLengths(m, paths, q, pws, L);
  } catch (const msk::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
