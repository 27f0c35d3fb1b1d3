#pragma once
// The shared command-line layer of every msk-* and phri-* tool (docs/style.md §7):
// the common flags with the same names everywhere, --version, and one place that turns
// exceptions into a one-line "tool: error: file:line: message" and an exit code
// (0 success, 1 some frame failed or internal failure, 2 bad usage or bad input).

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace cli {

enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitBadInput = 2 };

/// `message` as one line: line breaks become "; ", runs of over 120 characters without a space
/// are cut in the middle. Every error the tools print goes through it.
std::string OneLine(const std::string& message);
/// `text` with control characters and bytes that are not UTF-8 written as \xNN (OneLine does it too).
std::string Printable(const std::string& text);

/// Throws std::invalid_argument if `output` names the same file as one of `inputs` (by
/// filesystem identity when both exist, else by normalised path): writing it would destroy the
/// input. Empty names are ignored.
void RefuseOverwrite(const std::string& output, const std::vector<std::string>& inputs);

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

 private:
  std::string name_;
  CLI::App app_;
  bool quiet_ = false;
  bool progress_ = false;
};

}  // namespace cli
