#pragma once
/// @file
/// OpenSim's ExternalLoads setup file (the description is msk/id/external_load_spec.hpp): which columns of a data file (.mot/.sto) are a force,
/// its point of application and a torque, which body they act on, and the frames they are
/// expressed in. msk-id reads it; phri-robot hand-load writes it.

#include <ostream>
#include <string>
#include <vector>

#include "msk/id/external_load_spec.hpp"
#include "msk/id/external_loads.hpp"
#include "msk/model/model.hpp"

namespace msk {

/// Throws ParseError with file and line for malformed XML, a missing <ExternalLoads> or an
/// ExternalForce without applied_to_body or force_identifier.
ExternalLoads ReadExternalLoads(const std::string& path);
ExternalLoads ParseExternalLoads(const std::string& name, const std::string& content);

/// The data file's path: `loads.datafile` resolved against the folder of `setup_path`.
std::string ResolveExternalLoadsData(const std::string& setup_path, const ExternalLoads& loads);

/// The loads of a setup file placed on `model`: the setup, its data file (resolved as above) and
/// their match to the model's bodies — what a tool's --external-loads reads.
ExternalLoadSet ReadExternalLoadSet(const Model& model, const std::string& setup_path);

/// Writes the setup file (OpenSim 4 layout, Version 40000) atomically.
void WriteExternalLoads(const std::string& path, const ExternalLoads& loads);
void WriteExternalLoads(std::ostream& out, const ExternalLoads& loads);

}  // namespace msk
