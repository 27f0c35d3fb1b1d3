#pragma once
// Where test inputs live: all of them in the project's own tree. Reference results computed
// by other tools (OpenSim 4.6, SciPy, Pinocchio, the thesis author's DMP code) are copies in
// tests/reference/, each folder with the README that says how its numbers were produced.

#include <string>

namespace test {

/// Absolute path of a file in the project tree, e.g. ProjectPath("data/arm26_tutorial/...").
std::string ProjectPath(const std::string& relative);
/// Absolute path of a reference file: "reference/..." is under tests/, anything else
/// ("data/...", "models/...") under the project root. FAILs the test if the file is absent.
std::string ReferencePath(const std::string& relative);
/// A fresh empty scratch folder for this test case under the build tree (test_scratch/<name>/<test case>).
std::string ScratchDir(const std::string& name);
/// Reads a whole file (for comparing outputs).
std::string ReadText(const std::string& path);
void WriteText(const std::string& path, const std::string& text);
bool FileExists(const std::string& path);

}  // namespace test
