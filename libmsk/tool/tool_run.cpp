#include "msk/tool/tool_run.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "msk/io/atomic_file.hpp"
#include "msk/io/storage_file.hpp"

namespace msk {

void WriteToolOutputs(const ToolRun& run) {
  StagedOutputs out;
  for (const ToolOutput& o : run.outputs) {
    const std::filesystem::path folder = std::filesystem::path(o.path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);
    out.Stage(o.path, [&](std::ostream& s) {
      if (!o.text.empty()) s << o.text;
      else WriteStorage(s, o.table);
    });
  }
  out.Commit();
}

std::vector<std::pair<std::string, double>> ParseNameValues(const std::vector<std::string>& items, const std::string& flag) {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument(flag + " takes name=value, got '" + s + "'");
    double v = 0;
    size_t used = 0;
    try {
      v = std::stod(s.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() - eq - 1 || !std::isfinite(v))
      throw std::invalid_argument(flag + ": '" + s.substr(eq + 1) + "' is not a number (in '" + s + "')");
    out.emplace_back(s.substr(0, eq), v);
  }
  return out;
}

void RefuseOverwrite(const std::string& output, const std::vector<std::string>& inputs) {
  if (output.empty()) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(fs::absolute(output, ec), ec);
  for (const std::string& in : inputs) {
    if (in.empty()) continue;
    std::error_code e1, e2;
    const bool same = fs::exists(output, e1) && fs::exists(in, e2) ? fs::equivalent(output, in, e1)
                                                                   : fs::weakly_canonical(fs::absolute(in, e2), e2) == out;
    if (same) throw std::invalid_argument("the output " + output + " is also an input (" + in + "); choose another output");
  }
}

}  // namespace msk
