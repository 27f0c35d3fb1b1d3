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
};

/// Each returns a one-line summary for the log.
std::string RunFitts(const Inputs& in);
std::string RunGp(const Inputs& in);
std::string RunLwss(const Inputs& in);

}  // namespace phri_assess
