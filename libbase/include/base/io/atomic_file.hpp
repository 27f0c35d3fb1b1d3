#pragma once
/// @file
/// Output files appear whole or not at all: everything is written to a temporary name in the
/// destination's folder and renamed into place only when complete, so that a failed run never
/// leaves a partial file behind.

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace base {

/// Writes `path` through `write` atomically. Throws ParseError naming `path` if the file
/// cannot be created or written; rethrows anything `write` throws. Either way no file at
/// `path` is created or changed, and the temporary file is removed.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// A set of output files that appear together: each Stage() writes a temporary file; Commit()
/// renames them all into place. Destroying an uncommitted set removes its temporary files.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  void Stage(const std::string& path, const std::function<void(std::ostream&)>& write);
  void Commit();
  const std::vector<std::string>& paths() const { return finals_; }

 private:
  std::vector<std::string> temps_;
  std::vector<std::string> finals_;
  bool committed_ = false;
};

/// Text files that appear together in `folder` (made if missing): each (file name, text) staged,
/// then all committed (StagedOutputs). Returns nothing; throws as StagedOutputs does.
void WriteTextFilesTogether(const std::string& folder, const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace base
