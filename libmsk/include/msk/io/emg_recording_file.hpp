#pragma once
/// @file
/// sEMG recordings as msk-emg reads them: a time column (`time` or `t`) and one column per
/// channel, from CSV or .sto/.mot; the sampling rate comes from the time column, which must be
/// uniform.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "msk/io/csv_file.hpp"

namespace msk {

struct EmgRecording {
  std::string file, stem;  // stem: file name without folder and extension, for output names
  Eigen::VectorXd time;
  double fs = 0;
  std::vector<std::string> channels;
  Eigen::MatrixXd values;  // samples x channels
};

/// `channels` empty: every column but time. Throws msk::ParseError naming the file (and row)
/// for a missing time column or channel, non-increasing or non-uniform time.
EmgRecording ReadEmgRecording(const std::string& path, const std::vector<std::string>& channels);

/// A numeric table from named columns of equal length.
CsvTable CsvColumns(const std::vector<std::string>& labels, const std::vector<Eigen::VectorXd>& columns);

/// "<dir>/<stem><suffix>".
std::string StemPath(const std::string& dir, const std::string& stem, const std::string& suffix);

}  // namespace msk
