#pragma once
// The subcommands of msk-emg, one function each; main.cpp holds the flags.

#include <string>
#include <vector>

namespace msk_emg {

struct Inputs {
  std::vector<std::string> emg, channels;
  std::string output;
  // butter / process
  int order = 4;
  std::string band = "low";
  double cutoff = 4, cutoff_high = 0, fs = 1000;
  double trim = 0.5, rms_window = 0.25, rms_hop = 0.05, rest_from = 0.5, rest_to = 3.0;
  // fatigue
  int segment = 256, overlap = 128, parts = 3, smooth_window = 40;
  double smooth_sigma = 8;
  // stats
  std::string input;
  std::vector<std::string> anova, correlate;
  // grip
  std::string samples, model, force;
  std::vector<double> force_range;
  double knee_force = 0.3, outlier_sd = 3;
  std::vector<std::string> muscles{"FDPL", "FDPR", "FDPM", "FDPI", "EDCL", "EDCR", "EDCM", "EDCI"};
  // session / cohort
  std::string manifest, range_top = "hold";
  std::vector<std::string> sessions;
};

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
