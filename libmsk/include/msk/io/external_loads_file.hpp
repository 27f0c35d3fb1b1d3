#pragma once
/// @file
/// OpenSim's ExternalLoads setup file: which columns of a data file (.mot/.sto) are a force,
/// its point of application and a torque, which body they act on, and the frames they are
/// expressed in. msk-id reads it; phri-robot hand-load writes it.

#include <ostream>
#include <string>
#include <vector>

#include "msk/io/table.hpp"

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

/// Throws ParseError with file and line for malformed XML, a missing <ExternalLoads> or an
/// ExternalForce without applied_to_body or force_identifier.
ExternalLoads ReadExternalLoads(const std::string& path);
ExternalLoads ParseExternalLoads(const std::string& name, const std::string& content);

/// The data file's path: `loads.datafile` resolved against the folder of `setup_path`.
std::string ResolveExternalLoadsData(const std::string& setup_path, const ExternalLoads& loads);

/// Writes the setup file (OpenSim 4 layout, Version 40000) atomically.
void WriteExternalLoads(const std::string& path, const ExternalLoads& loads);
void WriteExternalLoads(std::ostream& out, const ExternalLoads& loads);

/// The three columns <identifier>x, <identifier>y, <identifier>z of a table, as indices;
/// throws ParseError naming `file` if one is missing.
std::vector<int> ExternalLoadColumns(const Table& data, const std::string& identifier, const std::string& file);

}  // namespace msk
