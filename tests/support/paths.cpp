#include "support/paths.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace test {

std::string ProjectPath(const std::string& relative) { return std::string(MSK_SOURCE_DIR) + "/" + relative; }

std::string ReferencePath(const std::string& relative) {
  const bool reference = relative.rfind("reference/", 0) == 0;
  const std::string p = std::string(MSK_SOURCE_DIR) + (reference ? "/tests/" : "/") + relative;
  if (!std::filesystem::exists(p)) FAIL("reference data absent from the repository: " << p);
  return p;
}

std::string ScratchDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(MSK_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

bool FileExists(const std::string& path) { return std::filesystem::exists(path); }

}  // namespace test
