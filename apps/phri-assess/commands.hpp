#pragma once
// The subcommands of phri-assess, one function each; main.cpp holds the flags.

#include <string>
#include <vector>

namespace phri_assess {

struct Inputs {
  std::string trials, output, train, predict, model;
  std::vector<std::string> paths, manifests;
  int members = 1, restarts = 5;
  double threshold = -1;
  bool raw = false;  ///< lwss: no z-normalisation
  bool online = false;  ///< gp: committee members added batch by batch
  double signal_variance = -1, length_scale = -1;  ///< gpc: the kernel (negative: chosen by the evidence)
  std::string method = "ovr";  ///< gpc: ovr (normalised one-vs-rest) or softmax (Monte Carlo, as the thesis)
};

/// Each returns a one-line summary for the log.
std::string RunFitts(const Inputs& in);
std::string RunGp(const Inputs& in);
std::string RunGpc(const Inputs& in);
std::string RunLwss(const Inputs& in);

}  // namespace phri_assess
