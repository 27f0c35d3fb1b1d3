#include "io/internal/setup_xml.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "msk/core/error.hpp"

namespace msk::internal {

void ParseXml(const std::string& name, const std::string& content, tinyxml2::XMLDocument& doc) {
  doc.Parse(content.c_str(), content.size());
  if (doc.Error()) throw ParseError(name, doc.ErrorLineNum(), 0, std::string("malformed XML: ") + doc.ErrorStr());
}

void LoadXml(const std::string& path, const char* what, tinyxml2::XMLDocument& doc) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, std::string("cannot open ") + what + " for reading");
  std::ostringstream s;
  s << in.rdbuf();
  if (s.str().empty()) throw ParseError(path, std::string("empty ") + what);
  ParseXml(path, s.str(), doc);
}

const tinyxml2::XMLElement* FindToolElement(const tinyxml2::XMLDocument& doc, const char* tag, const std::string& name) {
  const tinyxml2::XMLElement* root = doc.RootElement();
  const tinyxml2::XMLElement* e = root && std::string(root->Name()) == tag ? root : nullptr;
  if (!e && root) e = root->FirstChildElement(tag);
  if (!e) throw ParseError(name, root ? root->GetLineNum() : 0, 0, std::string("no <") + tag + "> element");
  return e;
}

std::string SetupFile(const OsimXml& x, const tinyxml2::XMLElement* tool, const char* tag, const std::string& setup_path) {
  const std::string v = Trim(x.TextOf(tool, tag));
  if (v.empty() || v == "Unassigned") return "";
  const std::filesystem::path p(v);
  return (p.is_absolute() ? p : std::filesystem::path(setup_path).parent_path() / p).lexically_normal().string();
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

bool ReadTimeRange(const OsimXml& x, const tinyxml2::XMLElement* tool, double& start, double& end) {
  const tinyxml2::XMLElement* tr = tool->FirstChildElement("time_range");
  if (!tr) return false;
  const std::vector<double> v = x.Numbers(tr);
  if (v.size() != 2) x.Fail(tr, "<time_range> needs two numbers");
  start = v[0];
  end = v[1];
  return true;
}

}  // namespace msk::internal
