#pragma once
// The subcommands of phri-assess, one function each; main.cpp holds the flags.

#include <string>
#include <vector>

#include "msk/io/csv_file.hpp"

namespace phri_assess {

struct Inputs {
  std::string trials, output, train, predict, model;
  std::vector<std::string> paths;
  int members = 1, restarts = 5;
  double threshold = -1;
};

/// Each returns a one-line summary for the log.
std::string RunFitts(const Inputs& in);
std::string RunGp(const Inputs& in);
std::string RunLwss(const Inputs& in);

/// A CSV table from rows of numbers.
msk::CsvTable Rows(const std::vector<std::string>& labels, const std::vector<std::vector<double>>& rows);

}  // namespace phri_assess
