#pragma once
// A progress line on stderr for runs longer than a second: silent for short runs, throttled
// to ten updates a second, overwritten in place, and finished with a newline.

#include <chrono>
#include <string>

namespace cli {

class Progress {
 public:
  /// `enabled` comes from Tool::show_progress(); `total` is the number of steps.
  Progress(bool enabled, std::string label, long total);
  ~Progress();
  void Update(long done);
  void Finish();

 private:
  bool enabled_;
  std::string label_;
  long total_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace cli
