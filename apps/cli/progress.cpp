#include "cli/progress.hpp"

#include <cstdio>

namespace cli {

namespace {
constexpr auto kQuietPeriod = std::chrono::seconds(1);
constexpr auto kRefresh = std::chrono::milliseconds(100);
}  // namespace

Progress::Progress(bool enabled, std::string label, long total)
    : enabled_(enabled), label_(std::move(label)), total_(total), start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { Finish(); }

void Progress::Update(long done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < kQuietPeriod || (printed_ && now - last_ < kRefresh)) return;
  last_ = now;
  printed_ = true;
  const double pct = total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 0.0;
  std::fprintf(stderr, "\r%s: %ld/%ld (%.0f%%)", label_.c_str(), done, total_, pct);
  std::fflush(stderr);
}

void Progress::Finish() {
  if (!printed_) return;
  std::fprintf(stderr, "\r%s: %ld/%ld (100%%)\n", label_.c_str(), total_, total_);
  printed_ = false;
}

}  // namespace cli
