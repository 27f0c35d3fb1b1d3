#include "base/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "base/core/error.hpp"

namespace base {
namespace {

// A name beside the destination, unique within this process and across processes.
std::string TemporaryNameFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                           std::to_string(counter.fetch_add(1));
  return (p.parent_path() / name).string();
}

void WriteTemporary(const std::string& temp, const std::string& path,
                    const std::function<void(std::ostream&)>& write) {
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) throw ParseError(path, "cannot create output file (does the folder exist and is it writable?)");
  try {
    write(out);
    out.flush();
    if (!out) throw ParseError(path, "write failed (disk full?)");
  } catch (...) {
    out.close();
    std::remove(temp.c_str());
    throw;
  }
  out.close();
  if (!out) {
    std::remove(temp.c_str());
    throw ParseError(path, "write failed while closing the file");
  }
}

void RenameInto(const std::string& temp, const std::string& path) {
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw ParseError(path, "cannot move the finished file into place");
  }
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temp = TemporaryNameFor(path);
  WriteTemporary(temp, path, write);
  RenameInto(temp, path);
}

StagedOutputs::~StagedOutputs() {
  if (committed_) return;
  for (const auto& t : temps_) std::remove(t.c_str());
}

void StagedOutputs::Stage(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temp = TemporaryNameFor(path);
  WriteTemporary(temp, path, write);
  temps_.push_back(temp);
  finals_.push_back(path);
}

void StagedOutputs::Commit() {
  // Runs writing the same folder at once must not leave a mixture of their files: the renames
  // of one set happen under an exclusive lock on the folder (a hidden lock file in it), so
  // the set seen afterwards is all one run's.
  std::vector<std::string> dirs;
  for (const auto& f : finals_) {
    const std::string d = std::filesystem::path(f).parent_path().string();
    dirs.push_back(d.empty() ? "." : d);
  }
  std::sort(dirs.begin(), dirs.end());  // one order for every process: no deadlock
  dirs.erase(std::unique(dirs.begin(), dirs.end()), dirs.end());
  std::vector<int> locks;
  for (const auto& d : dirs) {
    const int fd = ::open((std::filesystem::path(d) / ".msk_outputs.lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd >= 0 && ::flock(fd, LOCK_EX) == 0) locks.push_back(fd);
    else if (fd >= 0) ::close(fd);
  }
  try {
    for (size_t i = 0; i < temps_.size(); ++i) RenameInto(temps_[i], finals_[i]);
  } catch (...) {
    for (int fd : locks) ::close(fd);  // closing releases the lock
    throw;
  }
  for (int fd : locks) ::close(fd);
  committed_ = true;
}

void WriteTextFilesTogether(const std::string& folder, const std::vector<std::pair<std::string, std::string>>& files) {
  std::filesystem::create_directories(folder);
  StagedOutputs out;
  for (const auto& file : files) out.Stage((std::filesystem::path(folder) / file.first).string(), [&](std::ostream& o) { o << file.second; });
  out.Commit();
}

}  // namespace base
