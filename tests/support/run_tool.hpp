#pragma once
// Runs one of the built command-line tools and captures its exit code, stdout and stderr.

#include <string>

namespace test {

struct ToolResult {
  /// The tool's exit status; a tool killed by a signal gets 128 + the signal (as shells
  /// report it), which no tool returns on purpose (0 ok, 1 frame failure, 2 bad input).
  int exit_code = -1;
  int signal = 0;  ///< the signal that killed the tool, or 0
  std::string out;
  std::string err;
};

/// Runs `tool` (a name under the build's apps/ folder) with a shell-quoted argument string.
ToolResult RunTool(const std::string& tool, const std::string& args);

}  // namespace test
