#pragma once
/// @file
/// What an OpenSim ExternalLoads setup says (docs/requirements.md §5): which columns of a data table are a
/// force, its point of application and a torque, which body they act on, and the frames they are
/// expressed in. io/external_loads_file.hpp reads and writes it; id/ applies it.

#include <string>
#include <vector>

#include "msk/core/table.hpp"

namespace msk {

struct ExternalForceSpec {
  std::string name;
  std::string applied_to_body;
  std::string force_expressed_in_body = "ground";
  std::string point_expressed_in_body = "ground";
  std::string force_identifier;   ///< column prefix: <id>x, <id>y, <id>z
  std::string point_identifier;   ///< empty: applied at the body origin
  std::string torque_identifier;  ///< empty: no torque
  std::string data_source_name;   ///< informational in OpenSim 4; the datafile is shared
  bool disabled = false;
};

struct ExternalLoads {
  std::string name;
  std::string datafile;  ///< as written in the file (relative to it, usually)
  std::vector<ExternalForceSpec> forces;
};

/// The three columns <identifier>x, <identifier>y, <identifier>z of a table, as indices;
/// throws ParseError naming `file` if one is missing.
std::vector<int> ExternalLoadColumns(const Table& data, const std::string& identifier, const std::string& file);

}  // namespace msk
