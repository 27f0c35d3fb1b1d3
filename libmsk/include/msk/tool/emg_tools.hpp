#pragma once
/// @file
/// msk-emg's file-to-file commands as library tools (msk/tool/tool_run.hpp: the outputs in
/// memory, written together or not at all): `process` — per trial the rectified signal, the
/// linear envelope (full and trimmed), sliding RMS, and the participant's range normalisation
/// (thesis §5.3.4); `fatigue` — Welch PSD and FFT per part of each trial, mean and peak
/// frequencies, and a one-way ANOVA of the first trial's mean frequencies against the last's
/// (thesis §5.5.1's steps; msk-emg session runs §5.5.1 itself); `apply-grip` — a grip-force trace
/// through a grip model into the FDP/EDC activation msk-so --fix-activations holds.

#include <string>
#include <vector>

#include "msk/tool/tool_run.hpp"

namespace msk {

struct EmgProcessOptions {
  std::vector<std::string> emg, channels;  ///< recordings (one participant's trials); channels empty: all
  std::string output;                      ///< folder
  int order = 4;
  double cutoff = 4, trim = 0.5, rms_window = 0.25, rms_hop = 0.05, rest_from = 0.5, rest_to = 3.0;
};
ToolRun RunEmgProcess(const EmgProcessOptions& options);

struct EmgFatigueOptions {
  std::vector<std::string> emg, channels;
  std::string output;
  int segment = 256, overlap = 128, parts = 3, smooth_window = 40;
  double smooth_sigma = 8;
};
ToolRun RunEmgFatigue(const EmgFatigueOptions& options);

struct GripApplyOptions {
  std::string model, force, output;
  std::vector<std::string> channels;  ///< the force column, if the file has several
  std::vector<double> force_range;    ///< the participant's min and max grip force, N
  std::vector<std::string> muscles{"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"};
};
ToolRun RunGripApply(const GripApplyOptions& options);

}  // namespace msk
