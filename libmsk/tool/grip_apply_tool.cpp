// msk-emg apply-grip (msk/tool/emg_tools.hpp): a grip-force trace, range-normalised with the
// participant's range, through the grip model's inverse into the FDP/EDC activation .sto.

#include <cmath>
#include <stdexcept>

#include "msk/core/error.hpp"
#include "msk/emg/grip_model.hpp"
#include "msk/io/emg_recording_file.hpp"
#include "msk/io/grip_model_file.hpp"
#include "msk/tool/emg_tools.hpp"

namespace msk {

ToolRun RunGripApply(const GripApplyOptions& in) {
  const GripModel m = ReadGripModel(in.model);
  if (in.force_range.size() != 2 || !(std::isfinite(in.force_range[0]) && std::isfinite(in.force_range[1])) ||
      !(in.force_range[1] > in.force_range[0]))
    throw std::invalid_argument("--force-range takes the participant's minimum and maximum grip force (N), max > min");
  const EmgRecording r = ReadEmgRecording(in.force, in.channels.empty() ? std::vector<std::string>{} : in.channels);
  if (r.channels.size() != 1)
    throw ParseError(in.force, "needs exactly one grip-force column besides time (choose it with --channels)");
  Table out;
  out.name = "grip_activation";
  out.labels = in.muscles;
  out.time = r.time;
  out.values.resize(r.time.size(), static_cast<Eigen::Index>(in.muscles.size()));
  for (Eigen::Index k = 0; k < r.time.size(); ++k) {
    const double force = (r.values(k, 0) - in.force_range[0]) / (in.force_range[1] - in.force_range[0]);  // range-normalised
    out.values.row(k).setConstant(m.Activation(force));  // FDP and EDC co-contract (thesis §5.3.6)
  }
  ToolRun run;
  run.summary = std::to_string(r.time.size()) + " samples, activation " + std::to_string(out.values.col(0).minCoeff()) + " to " +
                std::to_string(out.values.col(0).maxCoeff()) + " for " + std::to_string(in.muscles.size()) + " muscles";
  run.outputs.emplace_back(in.output, std::move(out));
  return run;
}

}  // namespace msk
