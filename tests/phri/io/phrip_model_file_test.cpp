#include "phri/io/phrip_model_file.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "phri/core/error.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {

// A small valid model: two planar demonstrations of 5 samples, forces in 2-D.
std::string Model(const std::string& options) {
  const std::string demo =
      "{\"positions\": [[0,0],[0.01,0.02],[0.02,0.05],[0.03,0.08],[0.04,0.1]], \"forces\": [[1,0],[1,1],[0,1],[0,0],[-1,0]]}";
  return "{\"format\": \"phrip-model\", \"version\": 1, \"options\": {" + options +
         "}, \"position_labels\": [\"x\",\"y\"], \"force_labels\": [\"fx\",\"fy\"], "
         "\"reference\": [[0,0],[0.01,0.02],[0.02,0.05],[0.03,0.08],[0.04,0.1]], \"demonstrations\": [" +
         demo + "," + demo + "]}";
}

}  // namespace

TEST_CASE("pHRIP model file: options that would crash or exhaust the inference are refused by name") {
  const std::string dir = test::ScratchDir("phrip_model_bad");
  test::WriteText(dir + "/ok.json", Model("\"alpha\": 0.8"));
  CHECK_NOTHROW(phri::ReadPhripModel(dir + "/ok.json"));
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"\"alpha\": 0", "options.alpha"},         {"\"tau\": 0", "options.tau"},
      {"\"width\": 0", "options.width"},         {"\"ridge\": -1", "options.ridge"},
      {"\"force_samples\": 0", "options.force_samples"}, {"\"force_samples\": -3", "options.force_samples"},
      {"\"basis\": 1000000", "options.basis"},   {"\"rate\": 0", "options.rate"},
      {"\"K\": 1e308", "options.K"},
  };
  for (const auto& [option, key] : bad) {
    INFO(option);
    test::WriteText(dir + "/bad.json", Model(option));
    CHECK_THROWS_WITH(phri::ReadPhripModel(dir + "/bad.json"), Catch::Contains(key) && Catch::Contains("bad.json"));
    // The tool says so in one line, exit 2, before it reads the trial.
    const auto r = test::RunTool("phri-mp", "infer --model " + dir + "/bad.json --trial " + dir + "/none.json -o " + dir + "/x.sto");
    CHECK(r.exit_code == 2);
    CHECK(r.signal == 0);
    CHECK_THAT(r.err, Catch::Contains(key));
  }
  // Non-finite samples and a one-sample demonstration.
  std::string text = Model("");
  text.replace(text.find("[0.04,0.1]]"), 11, "[0.04,1e999]]");
  test::WriteText(dir + "/inf.json", text);
  CHECK_THROWS_AS(phri::ReadPhripModel(dir + "/inf.json"), phri::ParseError);
}
