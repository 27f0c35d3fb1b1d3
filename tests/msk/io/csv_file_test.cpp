#include "msk/io/csv_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "msk/core/error.hpp"
#include "support/paths.hpp"

TEST_CASE("csv: numbers round-trip exactly, empty cells are NaN where missing values are allowed") {
  const msk::CsvTable t = msk::ParseCsv("a.csv", "id,x,y\n0,0.1,1e-300\n1,,-3.25\n", msk::CsvMissing::kAllowed);
  REQUIRE(t.values.rows() == 2);
  CHECK(t.values(0, 2) == 1e-300);
  CHECK(std::isnan(t.values(1, 1)));
  const std::string out = test::ScratchDir("csv_roundtrip") + "/a.csv";
  msk::WriteCsv(out, t);
  const msk::CsvTable b = msk::ReadCsv(out, msk::CsvMissing::kAllowed);
  CHECK(b.labels == t.labels);
  CHECK(b.values(0, 1) == 0.1);
  CHECK(b.values(1, 2) == -3.25);
  CHECK(std::isnan(b.values(1, 1)));
}

TEST_CASE("csv: malformed files name the line and column") {
  auto error_of = [](const std::string& text) -> msk::ParseError {
    try {
      msk::ParseCsv("b.csv", text);
    } catch (const msk::ParseError& e) {
      return e;
    }
    FAIL("expected an error");
    return msk::ParseError("", "");
  };
  const auto width = error_of("a,b\n1,2\n3\n");
  CHECK(width.line() == 3);
  CHECK_THAT(width.what(), Catch::Contains("expected 2"));
  const auto cell = error_of("a,b\n1,zz\n");
  CHECK(cell.line() == 2);
  CHECK(cell.column() == 3);
  CHECK(error_of("").line() == 0);
  CHECK(error_of("a,,b\n").line() == 1);
}

TEST_CASE("csv: missing, infinite and huge cells are refused where the reader needs numbers") {
  auto error_of = [](const std::string& text, msk::CsvMissing missing) -> msk::ParseError {
    try {
      msk::ParseCsv("c.csv", text, missing);
    } catch (const msk::ParseError& e) {
      return e;
    }
    FAIL("expected an error for " << text);
    return msk::ParseError("", "");
  };
  for (const auto m : {msk::CsvMissing::kRefused, msk::CsvMissing::kAllowed}) {
    const auto inf = error_of("a,b\n1,2\n3,inf\n", m);
    CHECK(inf.line() == 3);
    CHECK(inf.column() == 3);
    CHECK_THAT(inf.what(), Catch::Contains("infinite or beyond"));
    CHECK(error_of("a,b\n1,-1e13\n", m).line() == 2);
  }
  const auto nan = error_of("a,b\n1,nan\n", msk::CsvMissing::kRefused);
  CHECK(nan.line() == 2);
  CHECK_THAT(nan.what(), Catch::Contains("not finite"));
  CHECK_THAT(error_of("a,b\n1,\n", msk::CsvMissing::kRefused).what(), Catch::Contains("empty cell"));
  // 1e12 itself is a number.
  CHECK(msk::ParseCsv("d.csv", "a\n1e12\n").values(0, 0) == 1e12);
}
