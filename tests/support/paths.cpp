#include "support/paths.hpp"

#include <catch2/catch.hpp>
#include <functional>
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
  // One folder per test case as well: CTest runs test cases in parallel (-j), and two that
  // chose the same name would wipe each other's files (seen: grip_model_file, urdf_bad).
  // The test case by a short hash of its name: the tools cut long unbroken runs in their
  // one-line errors, which the tests compare.
  const size_t hash = std::hash<std::string>{}(Catch::getResultCapture().getCurrentTestName());
  const std::filesystem::path p = std::filesystem::path(MSK_BINARY_DIR) / "test_scratch" / name / std::to_string(hash % 1000000);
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
