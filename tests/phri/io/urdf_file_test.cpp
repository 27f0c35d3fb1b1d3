#include "phri/io/urdf_file.hpp"

#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "phri/core/error.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

TEST_CASE("URDF reader: NaN numbers, joint cycles, two parents and deep nesting are one clear error, never a crash") {
  const std::string dir = test::ScratchDir("urdf_bad");
  const std::string sawyer = test::ReadText(test::ProjectPath("models/sawyer/sawyer.urdf"));
  const std::string end = "</robot>";
  const size_t close = sawyer.rfind(end);
  REQUIRE(close != std::string::npos);
  struct Case {
    std::string name, text, mentions;
  };
  std::string deep = "<robot name=\"r\">";
  for (int k = 0; k < 20000; ++k) deep += "<link name=\"a\">";
  for (int k = 0; k < 20000; ++k) deep += "</link>";
  deep += "</robot>";
  const std::vector<Case> cases = {
      {"nan", std::regex_replace(sawyer, std::regex("mass value=\"[^\"]*\""), "mass value=\"nan\"", std::regex_constants::format_first_only),
       "mass value=\"nan\""},
      {"cycle", sawyer.substr(0, close) + "<joint name=\"loop\" type=\"fixed\"><parent link=\"right_hand\"/><child link=\"base\"/></joint>\n" + end,
       "cycle"},
      {"two_parents", sawyer.substr(0, close) + "<joint name=\"again\" type=\"fixed\"><parent link=\"base\"/><child link=\"right_hand\"/></joint>\n" + end,
       "child of two joints"},
      {"deep", deep, "deep"},
      {"huge", std::regex_replace(sawyer, std::regex("xyz=\"[^\"]*\""), "xyz=\"1e308 0 0\"", std::regex_constants::format_first_only), "1e308"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string path = dir + "/" + c.name + ".urdf";
    test::WriteText(path, c.text);
    CHECK_THROWS_WITH(phri::ReadUrdf(path, "base", "right_hand"), Catch::Contains(c.mentions));
    const auto r = test::RunTool("phri-robot", "fk --robot " + path + " --joints " + test::ReferencePath("reference/pinocchio-sawyer/q.csv") + " -o " + dir + "/x.csv");
    CHECK(r.exit_code == 2);
    CHECK(r.signal == 0);
    int lines = 0;
    for (char ch : r.err) lines += ch == '\n';
    CHECK(lines == 1);
  }
  CHECK_FALSE(test::FileExists(dir + "/x.csv"));
  // The Sawyer itself still reads, with no message of urdfdom's.
  const auto ok = test::RunTool("phri-robot", "fk --robot " + test::ProjectPath("models/sawyer/sawyer.urdf") + " --joints " +
                                                  test::ReferencePath("reference/pinocchio-sawyer/q.csv") + " -o " + dir + "/ok.csv");
  CHECK(ok.exit_code == 0);
}
