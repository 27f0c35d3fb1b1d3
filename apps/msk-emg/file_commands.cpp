// msk-emg butter | process | fatigue | apply-grip: filter design here; the others are libmsk's
// tools (msk/tool/emg_tools.hpp).

#include <cmath>
#include <filesystem>

#include "commands.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/butterworth.hpp"
#include "msk/io/emg_recording_file.hpp"
#include "msk/tool/emg_tools.hpp"

namespace msk_emg {
namespace {

// The library's message names the flag: "--band must be …".
msk::FilterBand Band(const std::string& b) {
  try {
    return msk::ParseFilterBand(b);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--") + e.what());
  }
}

}  // namespace

std::string RunButter(const Inputs& in) {
  const msk::TransferFunction tf = msk::DesignButterworth(in.order, Band(in.band), in.fs, in.cutoff, in.cutoff_high);
  msk::WriteCsv(in.output, msk::CsvColumns({"index", "b", "a"}, {Eigen::VectorXd::LinSpaced(tf.a.size(), 0, tf.a.size() - 1), tf.b, tf.a}));
  return "order " + std::to_string(in.order) + " " + in.band + "-pass: " + std::to_string(tf.a.size()) + " coefficients";
}

// The file-to-file commands are libmsk's tools (msk/tool/emg_tools.hpp): the flags filled
// their options (main.cpp), the outputs are written together.
namespace {
std::string Finish(const msk::ToolRun& run) {
  msk::WriteToolOutputs(run);
  return run.summary;
}
}  // namespace

std::string RunProcess(const Inputs& in) { return Finish(msk::RunEmgProcess(in.process)); }
std::string RunFatigue(const Inputs& in) { return Finish(msk::RunEmgFatigue(in.fatigue)); }
std::string RunApplyGrip(const Inputs& in) { return Finish(msk::RunGripApply(in.apply)); }

}  // namespace msk_emg
