#include "msk/tool/motion_inputs.hpp"

#include "msk/core/error.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/external_loads_file.hpp"
#include "msk/io/storage_file.hpp"

namespace msk {

MotionInputs ReadMotionInputs(const msk::Model& model, const std::string& coords_path, double lowpass, const std::string& loads_path,
                              msk::AccelerationSource source) {
  MotionInputs in;
  in.motion = msk::ReadStorage(coords_path);
  const msk::Table& motion = in.motion;
  if (motion.num_frames() < 3) throw msk::ParseError(coords_path, "needs at least 3 frames to differentiate");
  for (int k = 1; k < motion.num_frames(); ++k)
    if (!(motion.time[k] > motion.time[k - 1]))
      throw msk::ParseError(coords_path, "time must increase: row " + std::to_string(k + 1) + " at t = " + std::to_string(motion.time[k]));
  try {
    const Eigen::MatrixXd Q = msk::CoordinatesFromTable(model, motion);  // nq x frames
    in.smoothed = msk::SmoothCoordinates(motion.time, Q.transpose(), lowpass, source);
  } catch (const std::invalid_argument& e) {
    throw msk::ParseError(coords_path, e.what());
  }
  if (!loads_path.empty()) in.loads = msk::ReadExternalLoadSet(model, loads_path);
  return in;
}

}  // namespace msk
