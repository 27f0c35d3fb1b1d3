#pragma once
// msk-ik's inputs after merging the setup file and the flags, and the run itself.

#include <string>
#include <vector>

#include "cli/progress.hpp"

namespace msk_ik {

struct Inputs {
  std::string model, markers, output, setup, errors;
  std::vector<std::string> weights, lock;
  std::vector<double> time_range;
  int max_iterations = 100;
};

struct Summary {
  int frames = 0, failed = 0;
  double worst_rms = 0, worst_max = 0;  // m
  double ms_per_frame = 0;
  std::string outputs;
};

Summary Run(Inputs in, bool progress);

}  // namespace msk_ik
