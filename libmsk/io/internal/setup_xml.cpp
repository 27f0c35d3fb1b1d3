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
  std::string v = x.TextOf(tool, tag);
  const auto a = v.find_first_not_of(" \t\r\n"), b = v.find_last_not_of(" \t\r\n");
  v = a == std::string::npos ? "" : v.substr(a, b - a + 1);
  if (v.empty() || v == "Unassigned") return "";
  const std::filesystem::path p(v);
  return (p.is_absolute() ? p : std::filesystem::path(setup_path).parent_path() / p).lexically_normal().string();
}

}  // namespace msk::internal
