#include "msk/io/id_setup_file.hpp"

#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/internal/osim_xml.hpp"
#include "msk/core/error.hpp"

namespace msk {

IdSetup ReadIdSetup(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open ID setup file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  tinyxml2::XMLDocument doc;
  doc.Parse(text.c_str(), text.size());
  if (doc.Error()) throw ParseError(path, doc.ErrorLineNum(), 0, std::string("malformed XML: ") + doc.ErrorStr());
  const internal::OsimXml x(path);
  const tinyxml2::XMLElement* root = doc.RootElement();
  const tinyxml2::XMLElement* tool = root && std::string(root->Name()) == "InverseDynamicsTool" ? root : nullptr;
  if (!tool && root) tool = root->FirstChildElement("InverseDynamicsTool");
  if (!tool) throw ParseError(path, root ? root->GetLineNum() : 0, 0, "no <InverseDynamicsTool> element");
  IdSetup s;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto file = [&](const char* tag) {
    std::string v = x.TextOf(tool, tag);
    const auto a = v.find_first_not_of(" \t\r\n"), b = v.find_last_not_of(" \t\r\n");
    v = a == std::string::npos ? "" : v.substr(a, b - a + 1);
    if (v.empty() || v == "Unassigned") return std::string();
    const std::filesystem::path p(v);
    return (p.is_absolute() ? p : dir / p).lexically_normal().string();
  };
  s.model_file = file("model_file");
  s.coordinates_file = file("coordinates_file");
  s.external_loads_file = file("external_loads_file");
  s.output_gen_force_file = file("output_gen_force_file");
  s.results_directory = file("results_directory");
  s.lowpass_cutoff = x.NumberOf(tool, "lowpass_cutoff_frequency_for_coordinates", -1.0);
  if (const tinyxml2::XMLElement* tr = tool->FirstChildElement("time_range")) {
    const std::vector<double> v = x.Numbers(tr);
    if (v.size() != 2) x.Fail(tr, "<time_range> needs two numbers");
    s.has_time_range = true;
    s.time_start = v[0];
    s.time_end = v[1];
  }
  std::istringstream ex(x.TextOf(tool, "forces_to_exclude"));
  for (std::string w; ex >> w;) s.forces_to_exclude.push_back(w);
  return s;
}

}  // namespace msk
