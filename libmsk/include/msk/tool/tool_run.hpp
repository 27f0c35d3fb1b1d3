#pragma once
/// @file
/// What every OpenSim-style tool of libmsk (InverseKinematicsTool, InverseDynamicsTool,
/// StaticOptimization, MuscleAnalysis) hands back: the tables to write, under the names the
/// setup or the flags chose, and a one-line summary. A tool reads its inputs and runs; writing
/// is the caller's, so that a library user can keep the tables in memory and a command-line
/// tool can refuse to write a partial set (docs/architecture.md, "tools").

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "msk/core/table.hpp"

namespace msk {

/// Hooks a long run calls: warnings (one line each) and progress over its frames. Either may be empty.
struct ToolCallbacks {
  std::function<void(const std::string& line)> warn;
  std::function<void(int done, int total)> progress;
  void Warn(const std::string& line) const {
    if (warn) warn(line);
  }
  void Progress(int done, int total) const {
    if (progress) progress(done, total);
  }
};

struct ToolOutput {
  ToolOutput(std::string path_, Table table_) : path(std::move(path_)), table(std::move(table_)) {}
  ToolOutput(std::string path_, std::string document) : path(std::move(path_)), text(std::move(document)) {}
  std::string path;
  Table table;
  std::string text;  ///< a document written as it is (a model, a marker or scale set) instead of `table`, when not empty
};

struct ToolRun {
  std::vector<ToolOutput> outputs;  ///< in the order they are listed to the user
  int frames = 0;                   ///< frames computed
  int failed = 0;                   ///< of them, frames that did not converge or could not be solved
  double ms_per_frame = 0;          ///< wall time of the frame loop per frame
  std::string summary;              ///< one line: what was computed and written
  std::string failure;              ///< when failed > 0: "N of M frames not solved"
  std::string failure_listed;       ///< where the outputs list them: "see …_status.sto"
};

/// Writes every output of `run` together (msk::StagedOutputs): all files appear, or none does.
/// Creates the output folders.
void WriteToolOutputs(const ToolRun& run);

/// "name=value" items (flags such as --weights, --lock, --reserves): throws
/// std::invalid_argument naming `flag` for an item without '=' or a value that is not a number.
std::vector<std::pair<std::string, double>> ParseNameValues(const std::vector<std::string>& items, const std::string& flag);

/// Throws std::invalid_argument if `output` names the same file as one of `inputs` (by
/// filesystem identity when both exist, else by normalised path): writing it would destroy the
/// input. Empty names are ignored.
void RefuseOverwrite(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace msk
