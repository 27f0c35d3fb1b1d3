#pragma once
// The subcommands of msk-emg, one function each; flags.cpp holds their flags.

#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "msk/tool/emg_tools.hpp"

namespace msk_emg {

struct Inputs {
  // The file-to-file commands' flags bind straight to libmsk's tool options (their defaults are
  // the flags' defaults).
  msk::EmgProcessOptions process;
  msk::EmgFatigueOptions fatigue;
  msk::GripApplyOptions apply;
  std::string output;
  // butter
  int order = 4;
  std::string band = "low";
  double cutoff = 4, cutoff_high = 0, fs = 1000;
  // stats
  std::string input;
  std::vector<std::string> anova, correlate;
  // fit-grip
  std::string samples;
  double knee_force = 0.3, outlier_sd = 3;
  // session / cohort
  std::string manifest, range_top = "hold";
  std::vector<std::string> sessions;
};

/// The subcommands, their flags bound to `in`.
struct Commands {
  CLI::App *butter = nullptr, *process = nullptr, *fatigue = nullptr, *stats = nullptr, *fit = nullptr, *apply = nullptr, *session = nullptr,
           *cohort = nullptr;
};
Commands AddCommands(CLI::App& app, Inputs& in);

std::string RunButter(const Inputs& in);
std::string RunProcess(const Inputs& in);
std::string RunFatigue(const Inputs& in);
std::string RunStats(const Inputs& in);
std::string RunFitGrip(const Inputs& in);
std::string RunApplyGrip(const Inputs& in);
/// Returns the exit code (1 when trials were left out for a problem, the rest calibrated); `summary` is set.
int RunSession(const Inputs& in, std::string& summary);
std::string RunCohort(const Inputs& in);

}  // namespace msk_emg
