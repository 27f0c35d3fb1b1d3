#include "msk/io/atomic_file.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

#include "msk/core/error.hpp"
#include "support/paths.hpp"

TEST_CASE("atomic write: a failing writer leaves neither the file nor a temporary") {
  const std::string dir = test::ScratchDir("atomic_fail");
  const std::string path = dir + "/out.sto";
  test::WriteText(path, "old contents");
  CHECK_THROWS_WITH(msk::WriteFileAtomically(path,
                                             [](std::ostream& out) {
                                               out << "half written";
                                               throw std::runtime_error("frame 7 failed");
                                             }),
                    "frame 7 failed");
  CHECK(test::ReadText(path) == "old contents");
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  CHECK(n == 1);
}

TEST_CASE("atomic write: success replaces the file, a missing folder is an error naming the file") {
  const std::string dir = test::ScratchDir("atomic_ok");
  msk::WriteFileAtomically(dir + "/a.txt", [](std::ostream& out) { out << "new"; });
  CHECK(test::ReadText(dir + "/a.txt") == "new");
  CHECK_THROWS_WITH(msk::WriteFileAtomically(dir + "/missing/b.txt", [](std::ostream& out) { out << "x"; }),
                    Catch::Contains("missing/b.txt: cannot create output file"));
}

TEST_CASE("staged outputs appear together or not at all") {
  const std::string dir = test::ScratchDir("staged");
  {
    msk::StagedOutputs set;
    set.Stage(dir + "/one.sto", [](std::ostream& out) { out << "1"; });
    CHECK_FALSE(test::FileExists(dir + "/one.sto"));
    CHECK_THROWS(set.Stage(dir + "/two.sto", [](std::ostream&) { throw std::runtime_error("boom"); }));
  }  // not committed: nothing appears
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  CHECK(n == 0);
  msk::StagedOutputs ok;
  ok.Stage(dir + "/one.sto", [](std::ostream& out) { out << "1"; });
  ok.Stage(dir + "/two.sto", [](std::ostream& out) { out << "2"; });
  ok.Commit();
  CHECK(test::ReadText(dir + "/two.sto") == "2");
}
