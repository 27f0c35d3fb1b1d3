#include "support/run_tool.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "support/paths.hpp"

namespace test {

ToolResult RunTool(const std::string& tool, const std::string& args) {
  // Tests run in parallel: every call captures into its own folder.
  static int calls = 0;
  const std::string dir = ScratchDir("run_tool_" + tool + "_" + std::to_string(::getpid()) + "_" + std::to_string(++calls));
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  // exec: the shell is replaced by the tool, so a crash is seen as the tool's signal instead
  // of the shell's ordinary exit status.
  const std::string cmd = "exec " + std::string(MSK_BINARY_DIR) + "/apps/" + tool + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  ToolResult r;
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
    if (r.exit_code > 128) r.signal = r.exit_code - 128;  // a shell that did not exec
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
    r.exit_code = 128 + r.signal;
  }
  r.out = ReadText(out);
  r.err = ReadText(err);
  return r;
}

}  // namespace test
