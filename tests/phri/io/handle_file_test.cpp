#include "phri/io/handle_file.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "phri/core/error.hpp"
#include "support/paths.hpp"

TEST_CASE("handle file: a field of the wrong JSON type or an absurd value is a ParseError, not an escaping JSON exception") {
  // The fuzzer's find: "name": 0.0 made nlohmann's type_error escape the reader (std::terminate
  // in the harness, "internal error" and exit 1 in the tools).
  const std::string dir = test::ScratchDir("handle_bad");
  const std::string good = test::ReadText(test::ProjectPath("models/sawyer/handle.json"));
  REQUIRE_NOTHROW(phri::ReadHandle(test::ProjectPath("models/sawyer/handle.json")));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  test::WriteText(dir + "/name.json", with("\"name\": \"sawyer_ft_handle\"", "\"name\": 0.0"));
  CHECK_THROWS_AS(phri::ReadHandle(dir + "/name.json"), phri::ParseError);
  const size_t mass = good.find("\"mass\"");
  REQUIRE(mass != std::string::npos);
  const size_t colon = good.find(':', mass), end = good.find_first_of(",}", colon);
  test::WriteText(dir + "/mass.json", good.substr(0, colon + 1) + " 1e308" + good.substr(end));
  CHECK_THROWS_WITH(phri::ReadHandle(dir + "/mass.json"), Catch::Contains("mass") && Catch::Contains("1e6"));
}
