#include "msk/io/scale_setup_file.hpp"

#include <tinyxml2.h>

#include <sstream>

#include "io/internal/setup_xml.hpp"
#include "msk/core/error.hpp"

namespace msk {
namespace {

using tinyxml2::XMLElement;

const XMLElement* Objects(const XMLElement* parent, const char* set) {
  const XMLElement* s = parent ? parent->FirstChildElement(set) : nullptr;
  return s ? s->FirstChildElement("objects") : nullptr;
}

std::vector<std::string> Words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

std::vector<BodyScale> ReadScales(const internal::OsimXml& x, const XMLElement* objects) {
  std::vector<BodyScale> out;
  for (const XMLElement* e = objects ? objects->FirstChildElement("Scale") : nullptr; e; e = e->NextSiblingElement("Scale")) {
    if (!x.BoolOf(e, "apply", true)) continue;
    BodyScale b;
    b.segment = internal::Trim(x.TextOf(e, "segment"));
    if (b.segment.empty()) x.Fail(e, "a <Scale> needs a <segment>");
    const XMLElement* f = e->FirstChildElement("scales");
    if (!f) x.Fail(e, "the <Scale> of '" + b.segment + "' needs <scales>");
    b.factors = x.Vec3(f);
    out.push_back(b);
  }
  return out;
}

Measurement ReadMeasurement(const internal::OsimXml& x, const XMLElement* e) {
  Measurement m;
  m.name = e->Attribute("name") ? e->Attribute("name") : "";
  m.apply = x.BoolOf(e, "apply", true);
  const XMLElement* pairs = Objects(e, "MarkerPairSet");
  for (const XMLElement* p = pairs ? pairs->FirstChildElement("MarkerPair") : nullptr; p; p = p->NextSiblingElement("MarkerPair")) {
    const std::vector<std::string> w = Words(x.TextOf(p, "markers"));
    if (w.size() != 2) x.Fail(p, "a <MarkerPair> of measurement '" + m.name + "' needs two marker names, found " + std::to_string(w.size()));
    m.pairs.push_back({w[0], w[1]});
  }
  const XMLElement* bodies = Objects(e, "BodyScaleSet");
  for (const XMLElement* b = bodies ? bodies->FirstChildElement("BodyScale") : nullptr; b; b = b->NextSiblingElement("BodyScale")) {
    MeasurementAxes a;
    a.segment = b->Attribute("name") ? b->Attribute("name") : "";
    for (const std::string& w : Words(x.TextOf(b, "axes"))) {
      if (w == "X" || w == "x") a.axes[0] = true;
      else if (w == "Y" || w == "y") a.axes[1] = true;
      else if (w == "Z" || w == "z") a.axes[2] = true;
      else x.Fail(b, "measurement '" + m.name + "': axis '" + w + "' of body '" + a.segment + "' is not X, Y or Z");
    }
    m.bodies.push_back(a);
  }
  return m;
}

}  // namespace

ScaleSetup ReadScaleSetup(const std::string& path) {
  tinyxml2::XMLDocument doc;
  internal::LoadXml(path, "scale setup file", doc);
  const internal::OsimXml x(path);
  const XMLElement* tool = internal::FindToolElement(doc, "ScaleTool", path);
  ScaleSetup s;
  s.name = tool->Attribute("name") ? tool->Attribute("name") : "";
  s.mass = x.NumberOf(tool, "mass", -1.0);
  if (const XMLElement* g = tool->FirstChildElement("GenericModelMaker")) {
    s.model_file = internal::SetupFile(x, g, "model_file", path);
    s.marker_set_file = internal::SetupFile(x, g, "marker_set_file", path);
  }
  if (const XMLElement* m = tool->FirstChildElement("ModelScaler")) {
    s.scale_apply = x.BoolOf(m, "apply", true);
    for (const std::string& w : Words(x.TextOf(m, "scaling_order"))) {
      if (w != "measurements" && w != "manualScale")
        x.Fail(m->FirstChildElement("scaling_order"), "scaling_order entry '" + w + "' is not 'measurements' or 'manualScale'");
      s.scaling_order.push_back(w);
    }
    const XMLElement* ms = Objects(m, "MeasurementSet");
    for (const XMLElement* e = ms ? ms->FirstChildElement("Measurement") : nullptr; e; e = e->NextSiblingElement("Measurement"))
      s.measurements.push_back(ReadMeasurement(x, e));
    s.manual_scales = ReadScales(x, Objects(m, "ScaleSet"));
    s.scale_marker_file = internal::SetupFile(x, m, "marker_file", path);
    s.has_scale_time_range = internal::ReadTimeRange(x, m, s.scale_start, s.scale_end);
    s.preserve_mass_distribution = x.BoolOf(m, "preserve_mass_distribution", false);
    s.scaled_model_file = internal::SetupFile(x, m, "output_model_file", path);
    s.scale_file = internal::SetupFile(x, m, "output_scale_file", path);
  } else {
    s.scale_apply = false;
  }
  if (const XMLElement* p = tool->FirstChildElement("MarkerPlacer")) {
    s.place_apply = x.BoolOf(p, "apply", true);
    s.tasks = internal::ReadIkTasks(x, p);
    s.place_marker_file = internal::SetupFile(x, p, "marker_file", path);
    s.coordinate_file = internal::SetupFile(x, p, "coordinate_file", path);
    s.has_place_time_range = internal::ReadTimeRange(x, p, s.place_start, s.place_end);
    s.motion_file = internal::SetupFile(x, p, "output_motion_file", path);
    s.placed_model_file = internal::SetupFile(x, p, "output_model_file", path);
    s.marker_set_output_file = internal::SetupFile(x, p, "output_marker_file", path);
    s.max_marker_movement = x.NumberOf(p, "max_marker_movement", -1.0);
  } else {
    s.place_apply = false;
  }
  return s;
}

std::string FormatScaleSet(const std::vector<BodyScale>& scales) {
  const auto num = internal::ShortestNumber;
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n  <ScaleSet name=\"ScaleSet\">\n    <objects>\n";
  for (const BodyScale& b : scales)
    o << "      <Scale>\n        <scales> " << num(b.factors.x()) << " " << num(b.factors.y()) << " " << num(b.factors.z()) << "</scales>\n"
      << "        <segment>" << b.segment << "</segment>\n        <apply>true</apply>\n      </Scale>\n";
  o << "    </objects>\n    <groups />\n  </ScaleSet>\n</OpenSimDocument>\n";
  return o.str();
}

std::vector<BodyScale> ReadScaleSet(const std::string& path) {
  tinyxml2::XMLDocument doc;
  internal::LoadXml(path, "scale set file", doc);
  const internal::OsimXml x(path);
  const XMLElement* set = internal::FindToolElement(doc, "ScaleSet", path);
  return ReadScales(x, set->FirstChildElement("objects"));
}

}  // namespace msk
