#include "msk/io/id_setup_file.hpp"

#include <tinyxml2.h>

#include <sstream>

#include "io/internal/setup_xml.hpp"
#include "msk/core/error.hpp"

namespace msk {

IdSetup ReadIdSetup(const std::string& path) {
  tinyxml2::XMLDocument doc;
  internal::LoadXml(path, "ID setup file", doc);
  const internal::OsimXml x(path);
  const tinyxml2::XMLElement* tool = internal::FindToolElement(doc, "InverseDynamicsTool", path);
  IdSetup s;
  auto file = [&](const char* tag) { return internal::SetupFile(x, tool, tag, path); };
  s.model_file = file("model_file");
  s.coordinates_file = file("coordinates_file");
  s.external_loads_file = file("external_loads_file");
  s.output_gen_force_file = file("output_gen_force_file");
  s.results_directory = file("results_directory");
  s.lowpass_cutoff = x.NumberOf(tool, "lowpass_cutoff_frequency_for_coordinates", -1.0);
  s.has_time_range = internal::ReadTimeRange(x, tool, s.time_start, s.time_end);
  std::istringstream ex(x.TextOf(tool, "forces_to_exclude"));
  for (std::string w; ex >> w;) s.forces_to_exclude.push_back(w);
  return s;
}

}  // namespace msk
