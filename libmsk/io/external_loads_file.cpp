#include "msk/io/external_loads_file.hpp"

#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/internal/setup_xml.hpp"
#include "msk/core/error.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/storage_file.hpp"

namespace msk {

ExternalLoads ParseExternalLoads(const std::string& name, const std::string& content) {
  tinyxml2::XMLDocument doc;
  internal::ParseXml(name, content, doc);
  const internal::OsimXml x(name);
  const tinyxml2::XMLElement* el = internal::FindToolElement(doc, "ExternalLoads", name);  // root or under <OpenSimDocument>
  ExternalLoads loads;
  loads.name = el->Attribute("name") ? el->Attribute("name") : "";
  loads.datafile = x.TextOf(el, "datafile");
  const tinyxml2::XMLElement* objects = el->FirstChildElement("objects");
  for (const tinyxml2::XMLElement* f = objects ? objects->FirstChildElement() : nullptr; f; f = f->NextSiblingElement()) {
    if (std::string(f->Name()) != "ExternalForce")
      x.Fail(f, "unsupported element " + internal::OsimXml::Describe(f) + " in ExternalLoads (only ExternalForce)");
    ExternalForceSpec s;
    s.name = f->Attribute("name") ? f->Attribute("name") : "";
    s.disabled = x.BoolOf(f, "isDisabled", false) || !x.BoolOf(f, "appliesForce", true);
    s.applied_to_body = x.TextOf(f, "applied_to_body");
    s.force_expressed_in_body = x.TextOf(f, "force_expressed_in_body", "ground");
    s.point_expressed_in_body = x.TextOf(f, "point_expressed_in_body", "ground");
    s.force_identifier = x.TextOf(f, "force_identifier");
    s.point_identifier = x.TextOf(f, "point_identifier");
    s.torque_identifier = x.TextOf(f, "torque_identifier");
    s.data_source_name = x.TextOf(f, "data_source_name");
    if (s.applied_to_body.empty()) x.Fail(f, internal::OsimXml::Describe(f) + " has no applied_to_body");
    if (s.force_identifier.empty() && s.torque_identifier.empty())
      x.Fail(f, internal::OsimXml::Describe(f) + " has neither force_identifier nor torque_identifier");
    loads.forces.push_back(s);
  }
  return loads;
}

ExternalLoads ReadExternalLoads(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open external loads file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  if (s.str().empty()) throw ParseError(path, "empty external loads file");
  return ParseExternalLoads(path, s.str());
}

std::string ResolveExternalLoadsData(const std::string& setup_path, const ExternalLoads& loads) {
  const std::filesystem::path data(loads.datafile);
  if (data.empty()) throw ParseError(setup_path, "<datafile> is empty: the external loads name no data file");
  if (data.is_absolute()) return data.string();
  return (std::filesystem::path(setup_path).parent_path() / data).lexically_normal().string();
}

void WriteExternalLoads(const std::string& path, const ExternalLoads& loads) {
  WriteFileAtomically(path, [&](std::ostream& o) { WriteExternalLoads(o, loads); });
}

void WriteExternalLoads(std::ostream& o, const ExternalLoads& loads) {
  {
    auto tag = [&](const char* indent, const char* name, const std::string& value) {
      o << indent << '<' << name << '>' << value << "</" << name << ">\n";
    };
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n";
    o << "\t<ExternalLoads name=\"" << loads.name << "\">\n\t\t<objects>\n";
    for (const ExternalForceSpec& f : loads.forces) {
      o << "\t\t\t<ExternalForce name=\"" << f.name << "\">\n";
      const char* in = "\t\t\t\t";
      tag(in, "isDisabled", f.disabled ? "true" : "false");
      tag(in, "applied_to_body", f.applied_to_body);
      tag(in, "force_expressed_in_body", f.force_expressed_in_body);
      tag(in, "point_expressed_in_body", f.point_expressed_in_body);
      tag(in, "force_identifier", f.force_identifier);
      tag(in, "point_identifier", f.point_identifier);
      tag(in, "torque_identifier", f.torque_identifier);
      tag(in, "data_source_name", f.data_source_name);
      o << "\t\t\t</ExternalForce>\n";
    }
    o << "\t\t</objects>\n\t\t<groups />\n";
    tag("\t\t", "datafile", loads.datafile);
    o << "\t</ExternalLoads>\n</OpenSimDocument>\n";
  }
}

ExternalLoadSet ReadExternalLoadSet(const Model& model, const std::string& setup_path) {
  const ExternalLoads spec = ReadExternalLoads(setup_path);
  const std::string data = ResolveExternalLoadsData(setup_path, spec);
  return ExternalLoadSet(model, spec, ReadStorage(data), data);
}

}  // namespace msk
