#include "msk/core/frame_range.hpp"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "msk/core/error.hpp"

namespace {

// 0, 0.1, ..., 1.0 as a tool reads them (each a decimal rounded to double).
Eigen::VectorXd Times() {
  Eigen::VectorXd t(11);
  for (int k = 0; k < 11; ++k) t[k] = k / 10.0;
  return t;
}

}  // namespace

TEST_CASE("frame range: OpenSim's analysis rule starts at the last frame at or before the start") {
  const Eigen::VectorXd t = Times();
  // [0.25, 0.7]: from 0.2 (the last frame at or before 0.25) to 0.7.
  auto r = msk::SelectFrames(t, 0.25, 0.7);
  CHECK(r.first == 2);
  CHECK(r.last == 7);
  // Rounding: 0.3 written as 0.30000000001 still selects the frame at 0.3 as the start.
  r = msk::SelectFrames(t, 0.30000000001, 0.30000000001);
  CHECK(r.first == 3);
  CHECK(r.last == 3);
  // Before the first frame: from the first frame.
  r = msk::SelectFrames(t, -5, 0.05);
  CHECK(r.first == 0);
  CHECK(r.last == 0);
  CHECK_THROWS_AS(msk::SelectFrames(t, 1.5, 2), std::invalid_argument);
  CHECK_THROWS_AS(msk::SelectFrames(t, 0.5, 0.4), std::invalid_argument);
}

TEST_CASE("frame range: OpenSim's IK rule keeps the frames inside the range") {
  const Eigen::VectorXd t = Times();
  auto r = msk::SelectFramesInside(t, 0.25, 0.7);
  CHECK(r.first == 3);
  CHECK(r.last == 7);
  CHECK(r.size() == 5);
  r = msk::SelectFramesInside(t, -1, 5);
  CHECK(r.first == 0);
  CHECK(r.last == 10);
  // Inside the data but between two frames: no frame.
  CHECK_THROWS_WITH(msk::SelectFramesInside(t, 0.31, 0.39), Catch::Contains("no frame"));
}

TEST_CASE("frame range: a tool's --time-range: all frames when absent, usage and data errors told apart") {
  const Eigen::VectorXd t = Times();
  auto r = msk::SelectTimeRange(t, {}, "m.trc", msk::FrameRule::kInside);
  CHECK(r.first == 0);
  CHECK(r.last == 10);
  r = msk::SelectTimeRange(t, {0.25, 0.7}, "q.mot", msk::FrameRule::kAnalysis);
  CHECK(r.first == 2);
  CHECK_THROWS_AS(msk::SelectTimeRange(t, {0.7, 0.25}, "q.mot", msk::FrameRule::kAnalysis), std::invalid_argument);
  CHECK_THROWS_AS(msk::SelectTimeRange(t, {0.7}, "q.mot", msk::FrameRule::kAnalysis), std::invalid_argument);
  try {
    msk::SelectTimeRange(t, {3, 4}, "q.mot", msk::FrameRule::kInside);
    FAIL("a range outside the data was accepted");
  } catch (const msk::ParseError& e) {
    CHECK(e.file() == "q.mot");
    CHECK_THAT(e.what(), Catch::Contains("outside the data"));
  }
}

TEST_CASE("frame range: the indices of a range, every k-th") {
  CHECK(msk::FrameIndices({2, 7}) == std::vector<int>{2, 3, 4, 5, 6, 7});
  CHECK(msk::FrameIndices({2, 7}, 3) == std::vector<int>{2, 5});
  CHECK(msk::FrameIndices({0, -1}).empty());
  CHECK_THROWS_AS(msk::FrameIndices({0, 3}, 0), std::invalid_argument);
}
