#pragma once
// The shared command-line layer of every msk-* and phri-* tool (docs/style.md §7):
// the common flags with the same names everywhere, --version, and one place that turns
// exceptions into a one-line "tool: error: file:line: message" and an exit code
// (0 success, 1 some frame failed or internal failure, 2 bad usage or bad input).

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/progress.hpp"
#include "msk/tool/tool_run.hpp"

namespace cli {

enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2 };

/// `message` as one line: line breaks become "; ", runs of over 120 characters without a space
/// are cut in the middle. Every error the tools print goes through it.
std::string OneLine(const std::string& message);
/// `text` with control characters and bytes that are not UTF-8 written as \xNN (OneLine does it too).
std::string Printable(const std::string& text);

using msk::RefuseOverwrite;

class Tool {
 public:
  Tool(std::string name, const std::string& description);

  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }
  bool quiet() const { return quiet_; }
  /// Progress is shown on a terminal, or anywhere with --progress, never with --quiet.
  bool show_progress() const;

  // The common flags: same spelling and meaning in every tool.
  CLI::Option* AddModel(std::string& path, bool required = true);
  CLI::Option* AddOutput(std::string& path, const std::string& what, bool required = true);
  CLI::Option* AddMarkers(std::string& path, bool required = true);
  CLI::Option* AddCoordinates(std::string& path, bool required = true);
  CLI::Option* AddExternalLoads(std::string& path);

  /// Parses argv and runs `body`, whose return value is the exit code. Prints help,
  /// --version, usage errors and exceptions and returns the matching exit code.
  int Run(int argc, char** argv, const std::function<int()>& body);

  /// A one-line message on stderr unless --quiet.
  void Info(const std::string& message) const;
  void Warn(const std::string& message) const;
  /// Ends a run in which some frames failed (the outputs say which): prints "tool: error: message"
  /// as the last line and returns kExitFailure.
  int FramesFailed(const std::string& message) const;

  /// Hooks for a library tool (msk::Run…Tool): its warnings through Warn, its progress on one
  /// progress line labelled with the tool's name.
  msk::ToolCallbacks callbacks();
  /// The end of every tool run: writes the outputs together (none with `strict` when a frame
  /// failed), logs the summary, and returns the exit code (1 when a frame failed).
  int Finish(const msk::ToolRun& run, bool strict = false);

 private:
  std::string name_;
  CLI::App app_;
  bool quiet_ = false;
  bool progress_ = false;
  std::unique_ptr<Progress> progress_line_;
};

}  // namespace cli
