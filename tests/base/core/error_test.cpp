// One input error for both libraries: what() names the known parts of the place, and a handler
// for either library's name catches what the other throws.
#include <catch2/catch.hpp>

#include "msk/core/error.hpp"
#include "phri/core/error.hpp"

TEST_CASE("errors: ParseError names file, line and column, and is one type for msk and phri") {
  CHECK(std::string(base::ParseError("a.osim", 12, 3, "bad mass").what()) == "a.osim:12:3: bad mass");
  CHECK(std::string(base::ParseError("a.osim", 12, 0, "bad mass").what()) == "a.osim:12: bad mass");
  CHECK(std::string(base::ParseError("a.osim", "bad mass").what()) == "a.osim: bad mass");
  CHECK(std::string(base::ParseError("", 0, 0, "bad mass").what()) == "bad mass");
  const base::ParseError e("robot.urdf", 4, 7, "no joint");
  CHECK(e.file() == "robot.urdf");
  CHECK(e.line() == 4);
  CHECK(e.column() == 7);
  CHECK(e.message() == "no joint");
  bool caught = false;
  try {
    throw phri::ParseError("robot.urdf", 4, 7, "no joint");
  } catch (const msk::ParseError& m) {
    caught = m.line() == 4;
  }
  CHECK(caught);
}
