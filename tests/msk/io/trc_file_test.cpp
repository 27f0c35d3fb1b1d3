#include "msk/io/trc_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "msk/core/error.hpp"
#include "support/paths.hpp"

namespace {

const std::string kHeader =
    "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";

std::string Trc(const std::string& values_line, const std::string& body) {
  return kHeader + values_line + "\nFrame#\tTime\tA\t\t\tB\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n" + body;
}

void RequireTrcError(const std::string& text, int line, const std::string& fragment) {
  try {
    msk::ParseTrc("bad.trc", text);
    FAIL("no error for malformed input; expected one at line " << line);
  } catch (const msk::ParseError& e) {
    INFO(e.what());
    CHECK(e.line() == line);
    CHECK_THAT(e.what(), Catch::Contains(fragment));
  }
}

}  // namespace

TEST_CASE("trc: the arm26 tutorial markers round-trip exactly") {
  const msk::MarkerTable a = msk::ReadTrc(test::ProjectPath("data/arm26_tutorial/arm26_elbow_flex.trc"));
  REQUIRE(a.num_frames() == 121);
  REQUIRE(a.marker_names == std::vector<std::string>{"r_acromion", "r_humerus_epicondyle", "r_radius_styloid"});
  CHECK(a.units == msk::LengthUnit::kMillimetre);
  CHECK(a.data_rate == 120.0);
  // First row of the file: 1	0	-13.05452443	839.50547557	169.5054756 ...
  CHECK(a.frame_numbers[0] == 1);
  CHECK(a.position(0, 0).isApprox(Eigen::Vector3d(-13.05452443, 839.50547557, 169.5054756), 1e-15));
  const std::string out = test::ScratchDir("trc_roundtrip") + "/copy.trc";
  msk::WriteTrc(out, a);
  const msk::MarkerTable b = msk::ReadTrc(out);
  CHECK(b.marker_names == a.marker_names);
  CHECK(b.frame_numbers == a.frame_numbers);
  CHECK((b.time.array() == a.time.array()).all());
  CHECK((b.positions.array() == a.positions.array()).all());
}

TEST_CASE("trc: units convert on request and missing markers stay NaN") {
  msk::MarkerTable m =
      msk::ParseTrc("t.trc", Trc("100\t100\t2\t2\tmm\t100\t1\t2", "1\t0\t1\t2\t3\t\t\t\n2\t0.01\t4\t5\t6\tNaN\tnan\tNaN\n"));
  REQUIRE(m.num_frames() == 2);
  CHECK(std::isnan(m.positions(0, 3)));
  CHECK(std::isnan(m.positions(1, 5)));
  m.ConvertUnits(msk::LengthUnit::kMetre);
  CHECK(m.position(1, 0).isApprox(Eigen::Vector3d(0.004, 0.005, 0.006), 1e-15));
  const std::string out = test::ScratchDir("trc_missing") + "/m.trc";
  msk::WriteTrc(out, m);
  const msk::MarkerTable back = msk::ReadTrc(out);
  CHECK(back.units == msk::LengthUnit::kMetre);
  CHECK(std::isnan(back.positions(0, 4)));
  CHECK(back.positions(1, 2) == m.positions(1, 2));
}

TEST_CASE("trc: malformed files name the line") {
  RequireTrcError("", 0, "empty file");
  RequireTrcError("hello\n", 1, "not a TRC file");
  RequireTrcError(kHeader + "100\t100\t2\t2\tmm\t100\t1\t2\n", 3, "truncated TRC header");
  RequireTrcError(Trc("100\t100\t1\t2\tinches\t100\t1\t1", "1\t0\t1\t2\t3\t4\t5\t6\n"), 3, "unknown length unit 'inches'");
  RequireTrcError(Trc("100\t100\t1\t3\tmm\t100\t1\t1", "1\t0\t1\t2\t3\t4\t5\t6\n"), 4, "NumMarkers is 3");
  RequireTrcError(Trc("100\t100\t1\t2\tmm\t100\t1\t1", "1\t0\t1\t2\t3\t4\t5\n"), 7, "expected 8");
  RequireTrcError(Trc("100\t100\t1\t2\tmm\t100\t1\t1", "1\t0\t1\t2\t3\t4\t5\t6\t7\n"), 7, "expected 8");
  RequireTrcError(Trc("100\t100\t1\t2\tmm\t100\t1\t1", "1\t0\t1\tabc\t3\t4\t5\t6\n"), 7, "non-numeric marker coordinate 'abc'");
  RequireTrcError(Trc("100\t100\t3\t2\tmm\t100\t1\t3", "1\t0\t1\t2\t3\t4\t5\t6\n"), 3, "truncated");
  RequireTrcError(Trc("x100\t100\t1\t2\tmm\t100\t1\t1", "1\t0\t1\t2\t3\t4\t5\t6\n"), 3, "DataRate");
  RequireTrcError(std::string("PathFileType\t4\0\0garbage", 22), 1, "binary data");
}

TEST_CASE("trc: a first line with spaces after PathFileType and a value line padded with tabs read as OpenSim reads them") {
  // As the opensim-models walking trials are written (static_walk_2.trc).
  const std::string text =
      "PathFileType  4\t(X/Y/Z) C:\\data\\static.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
      "  100.0\t\t  100.0\t\t    2\t\t     2\t\t mm\t  100.0\t      1\t    2\n"
      "Frame#\tTime\tA\t\t\tB\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n"
      "1\t0.00\t1\t2\t3\t4\t5\t6\n2\t0.01\t1.5\t2\t3\t4\t5\t6.5\n";
  const msk::MarkerTable m = msk::ParseTrc("padded.trc", text);
  CHECK(m.data_rate == 100.0);
  CHECK(m.num_frames() == 2);
  CHECK(m.num_markers() == 2);
  CHECK(m.units == msk::LengthUnit::kMillimetre);
  CHECK(m.position(1, 1) == Eigen::Vector3d(4, 5, 6.5));
  RequireTrcError("PathFileTypeX\t4\n" + text.substr(text.find('\n') + 1), 1, "PathFileType");
}
