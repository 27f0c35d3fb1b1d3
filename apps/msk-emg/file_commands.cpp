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

// The file-to-file commands are libmsk's tools (msk/tool/emg_tools.hpp): the flags fill
// their options, the outputs are written together.
std::string RunProcess(const Inputs& in) {
  msk::EmgProcessOptions o;
  o.emg = in.emg;
  o.channels = in.channels;
  o.output = in.output;
  o.order = in.order;
  o.cutoff = in.cutoff;
  o.trim = in.trim;
  o.rms_window = in.rms_window;
  o.rms_hop = in.rms_hop;
  o.rest_from = in.rest_from;
  o.rest_to = in.rest_to;
  const msk::ToolRun run = msk::RunEmgProcess(o);
  msk::WriteToolOutputs(run);
  return run.summary;
}

std::string RunFatigue(const Inputs& in) {
  msk::EmgFatigueOptions o;
  o.emg = in.emg;
  o.channels = in.channels;
  o.output = in.output;
  o.segment = in.segment;
  o.overlap = in.overlap;
  o.parts = in.parts;
  o.smooth_window = in.smooth_window;
  o.smooth_sigma = in.smooth_sigma;
  const msk::ToolRun run = msk::RunEmgFatigue(o);
  msk::WriteToolOutputs(run);
  return run.summary;
}

std::string RunApplyGrip(const Inputs& in) {
  msk::GripApplyOptions o;
  o.model = in.model;
  o.force = in.force;
  o.output = in.output;
  o.channels = in.channels;
  o.force_range = in.force_range;
  o.muscles = in.muscles;
  const msk::ToolRun run = msk::RunGripApply(o);
  msk::WriteToolOutputs(run);
  return run.summary;
}

}  // namespace msk_emg
