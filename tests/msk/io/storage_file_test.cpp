#include "msk/io/storage_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "msk/core/error.hpp"
#include "support/paths.hpp"

namespace {

// Asserts that parsing `text` throws a ParseError at `line` whose message contains `fragment`.
void RequireStorageError(const std::string& text, int line, const std::string& fragment) {
  try {
    msk::ParseStorage("bad.sto", text);
    FAIL("no error for malformed input; expected one at line " << line);
  } catch (const msk::ParseError& e) {
    INFO(e.what());
    CHECK(e.file() == "bad.sto");
    CHECK(e.line() == line);
    CHECK_THAT(e.what(), Catch::Contains(fragment));
  }
}

const char* kGood =
    "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
    "time\ta\tb\n0.0\t1.5\t-2\n0.01\t1e-3\tnan\n";

}  // namespace

TEST_CASE("storage: arm26 tutorial IK and ID files round-trip exactly") {
  for (const char* rel : {"data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot",
                          "data/arm26_tutorial/InverseDynamics/FilteredResults/arm26_InverseDynamics.sto"}) {
    INFO(rel);
    const msk::Table a = msk::ReadStorage(test::ProjectPath(rel));
    // Values checked against the file text (OpenSim 4.6 output, printed with 8 decimals).
    REQUIRE(a.num_frames() == 121);
    REQUIRE(a.num_columns() == 2);
    const std::string out = test::ScratchDir("storage_roundtrip") + "/copy.sto";
    msk::WriteStorage(out, a);
    const msk::Table b = msk::ReadStorage(out);
    CHECK(b.labels == a.labels);
    CHECK(b.in_degrees == a.in_degrees);
    CHECK(b.name == a.name);
    // 17 significant digits: the text round trip must reproduce every double bit for bit.
    CHECK((b.time.array() == a.time.array()).all());
    CHECK((b.values.array() == a.values.array()).all());
  }
  const msk::Table ik = msk::ReadStorage(test::ProjectPath("data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot"));
  CHECK(ik.in_degrees);
  CHECK(ik.name == "Coordinates");
  CHECK(ik.labels == std::vector<std::string>{"r_shoulder_elev", "r_elbow_flex"});
  CHECK(ik.values(0, 0) == Approx(-0.03394423).epsilon(1e-15));
  CHECK(ik.values(0, 1) == Approx(-0.05440752).epsilon(1e-15));
}

TEST_CASE("storage: parses header keys, NaN and exponent notation") {
  const msk::Table t = msk::ParseStorage("good.sto", kGood);
  CHECK(t.name == "Coordinates");
  CHECK(t.in_degrees);
  REQUIRE(t.num_frames() == 2);
  CHECK(t.time[1] == 0.01);
  CHECK(t.values(1, 0) == 1e-3);
  CHECK(std::isnan(t.values(1, 1)));
  CHECK(t.GetMetadata("version") == "1");
  CHECK(t.FindColumn("b") == 1);
  CHECK(t.FindColumn("c") == -1);
  CHECK_THROWS_WITH(t.GetColumn("c"), Catch::Contains("columns are: a, b"));
}

TEST_CASE("storage: reads an OpenSim 3 header (datarows / datacolumns / range)") {
  const msk::Table t = msk::ParseStorage(
      "old.mot", "elbow flexion\ndatacolumns 2\ndatarows 3\nrange 0 0.2\nendheader\ntime  r_elbow_flex\n"
                 "0 10\n0.1 20\n0.2 30\n");
  CHECK(t.name == "elbow flexion");
  REQUIRE(t.num_frames() == 3);
  CHECK(t.values(2, 0) == 30.0);
  CHECK(t.GetMetadata("range") == "0 0.2");
}

TEST_CASE("storage: malformed files name the line") {
  RequireStorageError("", 0, "empty file");
  RequireStorageError("Coordinates\nversion=1\nnRows=2\n", 3, "no 'endheader'");
  RequireStorageError("Coordinates\nnRows=1\nnColumns=3\nendheader\ntime\ta\tb\n0\t1\n", 6, "expected 3");
  RequireStorageError("Coordinates\nnRows=1\nnColumns=3\nendheader\ntime\ta\tb\n0\t1\tx2\n", 6, "non-numeric value 'x2'");
  RequireStorageError("Coordinates\nnRows=3\nnColumns=3\nendheader\ntime\ta\tb\n0\t1\t2\n", 2, "truncated");
  RequireStorageError("Coordinates\nnColumns=4\nendheader\ntime\ta\tb\n0\t1\t2\n", 2, "nColumns=4");
  RequireStorageError("Coordinates\nendheader\nframe\ta\n0\t1\n", 3, "must be 'time'");
  RequireStorageError("Coordinates\ninDegrees=maybe\nendheader\ntime\ta\n", 2, "inDegrees");
  RequireStorageError(std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10), 1, "binary data");
}

TEST_CASE("storage: the column of a bad cell is reported") {
  try {
    msk::ParseStorage("c.sto", "x\nendheader\ntime\ta\n0\tq\n");
    FAIL("expected an error");
  } catch (const msk::ParseError& e) {
    CHECK(e.line() == 4);
    CHECK(e.column() == 3);
    CHECK(std::string(e.what()).rfind("c.sto:4:3: ", 0) == 0);
  }
}

TEST_CASE("storage: a missing file is an error naming it") {
  CHECK_THROWS_WITH(msk::ReadStorage("/nonexistent/x.sto"), Catch::Contains("/nonexistent/x.sto: cannot open"));
}

TEST_CASE("table: ValueAt interpolates linearly between frames and holds the end values") {
  msk::Table t;
  t.labels = {"a", "b"};
  t.time = Eigen::Vector3d(0.0, 0.1, 0.3);
  t.values.resize(3, 2);
  t.values << 1, 5, 2, 5, 6, 5;  // a: slope 10 then 20; b: constant
  CHECK(t.ValueAt(0, 0.05) == Approx(1.5).margin(1e-14));
  CHECK(t.ValueAt(0, 0.1) == Approx(2.0).margin(1e-14));
  CHECK(t.ValueAt(0, 0.25) == Approx(5.0).margin(1e-14));
  CHECK(t.ValueAt(0, -1.0) == 1.0);
  CHECK(t.ValueAt(0, 9.0) == 6.0);
  CHECK(t.ValueAt(1, 0.1234) == 5.0);  // exact where constant
  msk::Table one;
  one.labels = {"a"};
  one.time = Eigen::VectorXd::Constant(1, 0.5);
  one.values = Eigen::MatrixXd::Constant(1, 1, 0.7);
  CHECK(one.ValueAt(0, 0.2) == 0.7);
}
