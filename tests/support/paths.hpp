#pragma once
// Where test inputs live: the project's own tree (always there) and ../shared (reference
// data, possibly absent: a test that needs it fails and says that the data is missing,
// rather than passing without checking).

#include <string>

namespace test {

/// Absolute path of a file in the project tree, e.g. ProjectPath("data/arm26_tutorial/...").
std::string ProjectPath(const std::string& relative);
/// Absolute path of a file under ../shared; FAILs the test with a clear message if absent.
std::string SharedPath(const std::string& relative);
/// A fresh empty scratch folder for this test case under the build tree.
std::string ScratchDir(const std::string& name);
/// Reads a whole file (for comparing outputs).
std::string ReadText(const std::string& path);
void WriteText(const std::string& path, const std::string& text);
bool FileExists(const std::string& path);

}  // namespace test
