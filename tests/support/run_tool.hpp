#pragma once
// Runs one of the built command-line tools and captures its exit code, stdout and stderr.

#include <string>

namespace test {

struct ToolResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `tool` (a name under the build's apps/ folder) with a shell-quoted argument string.
ToolResult RunTool(const std::string& tool, const std::string& args);

}  // namespace test
