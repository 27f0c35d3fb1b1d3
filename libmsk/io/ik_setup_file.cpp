#include "msk/io/ik_setup_file.hpp"

#include <tinyxml2.h>

#include "io/internal/setup_xml.hpp"
#include "msk/core/error.hpp"

namespace msk {

std::vector<IkSetupTask> internal::ReadIkTasks(const OsimXml& x, const tinyxml2::XMLElement* tool) {
  std::vector<IkSetupTask> tasks;
  const tinyxml2::XMLElement* set = tool->FirstChildElement("IKTaskSet");
  const tinyxml2::XMLElement* objects = set ? set->FirstChildElement("objects") : nullptr;
  for (const tinyxml2::XMLElement* t = objects ? objects->FirstChildElement() : nullptr; t; t = t->NextSiblingElement()) {
    const std::string tag = t->Name();
    if (tag != "IKMarkerTask" && tag != "IKCoordinateTask") x.Fail(t, "unsupported IK task " + internal::OsimXml::Describe(t));
    IkSetupTask task;
    task.name = t->Attribute("name") ? t->Attribute("name") : "";
    if (task.name.empty()) x.Fail(t, "an IK task needs a name");
    task.apply = x.BoolOf(t, "apply", true);
    task.weight = x.NumberOf(t, "weight", 1.0);
    task.is_coordinate = tag == "IKCoordinateTask";
    if (task.is_coordinate) {
      task.value_type = internal::Trim(x.TextOf(t, "value_type", "default_value"));
      task.value = x.NumberOf(t, "value", 0.0);
      if (task.value_type != "default_value" && task.value_type != "manual_value" && task.value_type != "from_file")
        x.Fail(t, "value_type must be default_value, manual_value or from_file, not '" + task.value_type + "'");
    }
    tasks.push_back(task);
  }
  return tasks;
}

IkSetup ReadIkSetup(const std::string& path) {
  tinyxml2::XMLDocument doc;
  internal::LoadXml(path, "IK setup file", doc);
  const internal::OsimXml x(path);
  const tinyxml2::XMLElement* tool = internal::FindToolElement(doc, "InverseKinematicsTool", path);
  IkSetup s;
  s.name = tool->Attribute("name") ? tool->Attribute("name") : "";
  auto file = [&](const char* tag) { return internal::SetupFile(x, tool, tag, path); };
  s.model_file = file("model_file");
  s.marker_file = file("marker_file");
  s.coordinate_file = file("coordinate_file");
  s.output_motion_file = file("output_motion_file");
  s.results_directory = file("results_directory");
  s.accuracy = x.NumberOf(tool, "accuracy", 1e-5);
  s.has_time_range = internal::ReadTimeRange(x, tool, s.time_start, s.time_end);
  s.tasks = internal::ReadIkTasks(x, tool);
  return s;
}

}  // namespace msk
