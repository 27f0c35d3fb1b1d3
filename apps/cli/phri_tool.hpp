#pragma once
// The CLI layer for the tools that use libphri (phri-*, and msk-trial through libtrial): its
// phri::ParseError is bad input, exit 2, as msk::ParseError is. msk-* tools use cli::Tool and
// do not link libphri.

#include <string>
#include <utility>

#include "cli/tool.hpp"
#include "phri/core/error.hpp"

namespace cli {

class PhriTool : public Tool {
 public:
  PhriTool(std::string name, const std::string& description) : Tool(std::move(name), description) { AcceptInputErrors<phri::ParseError>(); }
};

}  // namespace cli
