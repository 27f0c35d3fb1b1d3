#include "msk/io/grip_model_file.hpp"

#include <catch2/catch.hpp>

#include "msk/core/error.hpp"
#include "support/paths.hpp"

namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = test::ScratchDir("grip_model_file") + "/" + name;
  test::WriteText(path, text);
  return path;
}

void RequireError(const std::string& text, const std::string& fragment) {
  const std::string path = Write("bad.json", text);
  try {
    (void)msk::ReadGripModel(path);
    FAIL("no error for " << text);
  } catch (const msk::ParseError& e) {
    INFO(e.what());
    CHECK(e.file() == path);
    CHECK_THAT(e.what(), Catch::Contains(fragment));
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("grip model file: the four parameters read back, the fit statistics ignored") {
  const auto m = msk::ReadGripModel(
      Write("ok.json", R"({"model": "x", "knee_force": 0.3, "knee_activation": 0.42, "slope_low": 0.71, "slope_high": 1.2,
                           "fit": {"rmse": 0.05}})"));
  CHECK(m.knee_force == 0.3);
  CHECK(m.knee_activation == 0.42);
  CHECK(m.slope_low == 0.71);
  CHECK(m.slope_high == 1.2);
  // The inverse at the knee gives the knee's activation back.
  CHECK(m.Activation(0.3) == Approx(0.42).margin(1e-12));
}

TEST_CASE("grip model file: malformed or out-of-range files are one-line errors naming the field") {
  RequireError("{", "not a grip model");
  RequireError("[1, 2]", "expected a JSON object");
  RequireError(R"({"knee_force": 0.3, "knee_activation": 0.5, "slope_low": 1})", "\"slope_high\"");
  RequireError(R"({"knee_force": "0.3", "knee_activation": 0.5, "slope_low": 1, "slope_high": 1})", "\"knee_force\" must be a number");
  RequireError(R"({"knee_force": 0.3, "knee_activation": 0.5, "slope_low": 0, "slope_high": 1})", "\"slope_low\" is 0");
  RequireError(R"({"knee_force": 0.3, "knee_activation": 1e300, "slope_low": 1, "slope_high": 1})", "\"knee_activation\"");
  RequireError(R"({"knee_force": 0.3, "knee_activation": 0.5, "slope_low": 1, "slope_high": -2})", "\"slope_high\" is -2");
  RequireError(R"({"knee_force": 1e999, "knee_activation": 0.5, "slope_low": 1, "slope_high": 1})", "not a grip model");
}
