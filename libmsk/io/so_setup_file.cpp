#include "msk/io/so_setup_file.hpp"

#include <tinyxml2.h>

#include <cstring>
#include <filesystem>
#include <sstream>

#include "io/internal/setup_xml.hpp"
#include "msk/core/error.hpp"

namespace msk {

SoSetup ReadSoSetup(const std::string& path) {
  tinyxml2::XMLDocument doc;
  internal::LoadXml(path, "static optimization setup file", doc);
  const internal::OsimXml x(path);
  const tinyxml2::XMLElement* tool = internal::FindToolElement(doc, "AnalyzeTool", path);
  SoSetup s;
  if (const char* n = tool->Attribute("name")) s.name = n;
  auto file = [&](const char* tag) { return internal::SetupFile(x, tool, tag, path); };
  s.model_file = file("model_file");
  s.coordinates_file = file("coordinates_file");
  s.external_loads_file = file("external_loads_file");
  s.results_directory = file("results_directory");
  s.lowpass_cutoff = x.NumberOf(tool, "lowpass_cutoff_frequency_for_coordinates", -1.0);
  s.replace_force_set = x.BoolOf(tool, "replace_force_set", false);
  {
    std::istringstream names(x.TextOf(tool, "force_set_files"));
    for (std::string f; names >> f;) {
      if (f == "Unassigned") continue;
      const std::filesystem::path fp(f);
      s.force_set_files.push_back((fp.is_absolute() ? fp : std::filesystem::path(path).parent_path() / fp).lexically_normal().string());
    }
  }
  if (tool->FirstChildElement("initial_time") && tool->FirstChildElement("final_time")) {
    s.has_time_range = true;
    s.initial_time = x.NumberOf(tool, "initial_time", 0.0);
    s.final_time = x.NumberOf(tool, "final_time", 0.0);
  }
  // The StaticOptimization analysis inside <AnalysisSet><objects>.
  const tinyxml2::XMLElement* so = nullptr;
  if (const tinyxml2::XMLElement* set = tool->FirstChildElement("AnalysisSet"))
    if (const tinyxml2::XMLElement* objects = set->FirstChildElement("objects"))
      so = objects->FirstChildElement("StaticOptimization");
  if (!so) x.Fail(tool, "the AnalyzeTool has no StaticOptimization analysis");
  s.activation_exponent = x.FiniteNumberOf(so, "activation_exponent", 2.0, 1.0, 10.0);  // Σ a^p: p < 1 is not convex
  s.use_muscle_physiology = x.BoolOf(so, "use_muscle_physiology", true);
  s.step_interval = static_cast<int>(x.NumberOf(so, "step_interval", 1.0));
  if (s.step_interval < 1) x.Fail(so, "<step_interval> must be a positive integer");
  if (!x.BoolOf(so, "use_model_force_set", true))
    x.Fail(so, "use_model_force_set false (coordinate actuators in place of the muscles) is not supported; give --reserves instead");
  return s;
}

}  // namespace msk
