#include "msk/io/vtp_file.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "msk/core/error.hpp"
#include "support/paths.hpp"

namespace {

// A triangle as its three vertex positions, rotated to start at the smallest index so that
// the same face read from another layout (or as a strip) compares equal with its orientation.
using Face = std::array<std::uint32_t, 3>;
std::set<Face> Faces(const msk::TriangleMesh& m) {
  std::set<Face> s;
  for (Face t : m.triangles) {
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
    s.insert(t);
  }
  return s;
}

}  // namespace

TEST_CASE("vtp: every binary layout VTK writes reads back as the ASCII original") {
  // Fixtures written by VTK 9's vtkXMLPolyDataWriter from the ASCII mesh (make_vtp_fixtures.py).
  const msk::TriangleMesh ascii = msk::ReadVtpFile(test::ReferencePath("models/geometry/r_patella.vtp"));
  REQUIRE(ascii.positions.size() == 72);
  REQUIRE(ascii.triangles.size() >= 80);
  for (const char* name : {"patella_binary_zlib.vtp", "patella_binary_raw.vtp", "patella_binary_zlib_uint64.vtp", "patella_appended_raw.vtp",
                           "patella_appended_base64_zlib.vtp"}) {
    INFO(name);
    const msk::TriangleMesh m = msk::ReadVtpFile(test::ProjectPath(std::string("tests/fixtures/vtp/") + name));
    REQUIRE(m.positions.size() == ascii.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) CHECK(m.positions[i] == ascii.positions[i]);  // float32 both ways: exact
    CHECK(m.triangles == ascii.triangles);
  }
}

TEST_CASE("vtp: triangle strips give the same faces, each the same way round") {
  const msk::TriangleMesh ascii = msk::ReadVtpFile(test::ReferencePath("models/geometry/r_patella.vtp"));
  const msk::TriangleMesh strips = msk::ReadVtpFile(test::ProjectPath("tests/fixtures/vtp/patella_strips.vtp"));
  REQUIRE(strips.positions.size() == ascii.positions.size());
  CHECK(strips.triangles.size() == ascii.triangles.size());
  CHECK(Faces(strips) == Faces(ascii));
}

TEST_CASE("vtp: every bundled bone mesh reads, with unit normals and indices in range") {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::ProjectPath("models/geometry"))) {
    if (e.path().extension() != ".vtp") continue;
    INFO(e.path().string());
    const msk::TriangleMesh m = msk::ReadVtpFile(e.path().string());
    ++files;
    REQUIRE(!m.triangles.empty());
    REQUIRE(m.normals.size() == m.positions.size());
    for (const auto& t : m.triangles)
      for (std::uint32_t i : t) REQUIRE(i < m.positions.size());
    for (const auto& n : m.normals) REQUIRE(std::abs(n.norm() - 1.0f) < 1e-4f);
  }
  CHECK(files == 130);
}

TEST_CASE("vtp: computed normals point out of a closed mesh") {
  // The patella is closed: the sum over faces of (area-weighted normal · centroid offset) > 0
  // when faces point outwards; the vertex normals follow the faces.
  msk::TriangleMesh m = msk::ReadVtpFile(test::ReferencePath("models/geometry/r_patella.vtp"));
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& p : m.positions) centre += p;
  centre /= static_cast<float>(m.positions.size());
  msk::ComputeVertexNormals(m);
  int outward = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) outward += m.normals[i].dot(m.positions[i] - centre) > 0 ? 1 : 0;
  CHECK(outward >= static_cast<int>(0.9 * static_cast<double>(m.positions.size())));
}

TEST_CASE("vtp: bad files are errors naming the file and line") {
  const std::string dir = test::ScratchDir("vtp_bad");
  const std::string good = test::ReadText(test::ProjectPath("tests/fixtures/vtp/patella_binary_zlib.vtp"));
  auto variant = [&](const std::string& name, std::string text) {
    const std::string path = dir + "/" + name;
    test::WriteText(path, text);
    return path;
  };
  SECTION("corrupt base64") {
    std::string t = good;
    const std::size_t at = t.find("format=\"binary\"");
    const std::size_t data = t.find('>', at) + 1;
    t.replace(t.find_first_not_of(" \n\t", data), 4, "!!!!");
    CHECK_THROWS_WITH(msk::ReadVtpFile(variant("b64.vtp", t)), Catch::Contains("b64.vtp:") && Catch::Contains("not valid base64"));
  }
  SECTION("truncated compressed data") {
    std::string t = good;
    const std::size_t at = t.find("format=\"binary\"");
    const std::size_t data = t.find('>', at) + 1;
    const std::size_t first = t.find_first_not_of(" \n\t\r", data);
    const std::size_t last = t.find_first_of(" \n\t\r<", first);  // the array's base64 text is [first, last)
    const std::size_t keep = (last - first) / 2 / 4 * 4;            // half of it, in whole base64 groups
    t.erase(first + keep, last - first - keep);
    CHECK_THROWS_WITH(msk::ReadVtpFile(variant("short.vtp", t)), Catch::Contains("short.vtp:") && (Catch::Contains("truncated") || Catch::Contains("zlib")));
  }
  SECTION("an index beyond the points") {
    const std::string ascii = test::ReadText(test::ReferencePath("models/geometry/r_patella.vtp"));
    std::string t = ascii;
    const std::size_t conn = t.find("Name=\"connectivity\"");
    const std::size_t data = t.find('>', conn) + 1;
    const std::size_t first = t.find_first_not_of(" \n\t\r", data);
    t.replace(first, t.find_first_of(" \n\t\r", first) - first, "9999");
    CHECK_THROWS_WITH(msk::ReadVtpFile(variant("index.vtp", t)), Catch::Contains("index.vtp:") && Catch::Contains("point index 9999"));
  }
  // Sizes in the file near 2^64 must not wrap round the reader's bounds checks (the fuzzer's
  // finding: a raw header word of 2^64 - 1 passed `8 + n <= size` and threw std::length_error).
  auto appended = [](const std::string& root_attributes, const std::string& header_words) {
    return "<VTKFile type=\"PolyData\" header_type=\"UInt64\"" + root_attributes +
           "><PolyData><Piece NumberOfPoints=\"1\"><Points><DataArray type=\"Float32\" format=\"appended\" offset=\"0\"/>"
           "</Points></Piece></PolyData><AppendedData encoding=\"raw\">_" +
           header_words + std::string(16, '\0') + "</AppendedData></VTKFile>";
  };
  const std::string all_ones(8, '\xff');
  auto word = [](std::uint64_t v) {  // little-endian UInt64
    std::string w(8, '\0');
    for (int i = 0; i < 8; ++i) w[static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xff);
    return w;
  };
  SECTION("a raw array whose byte count is 2^64 - 1") {
    CHECK_THROWS_WITH(msk::ReadVtpFile(variant("huge_raw.vtp", appended("", all_ones))),
                      Catch::Contains("huge_raw.vtp:1:") && Catch::Contains("truncated"));
  }
  SECTION("a zlib block whose compressed size is 2^64 - 1") {
    const std::string header = word(1) + word(12) + word(12) + all_ones;  // 1 block of 12 bytes
    CHECK_THROWS_WITH(msk::ReadVtpFile(variant("huge_zlib.vtp", appended(" compressor=\"vtkZLibDataCompressor\"", header))),
                      Catch::Contains("huge_zlib.vtp:1:") && Catch::Contains("truncated"));
  }
  SECTION("a NumberOfPoints whose triple wraps round to the values held") {
    // 3 * 6148914691236517206 = 2^64 + 2: two values would pass a multiplied size check.
    const std::string t =
        "<VTKFile type=\"PolyData\"><PolyData>\n<Piece NumberOfPoints=\"6148914691236517206\"><Points>"
        "<DataArray type=\"Float32\" format=\"ascii\">0 0</DataArray></Points></Piece></PolyData></VTKFile>";
    CHECK_THROWS_WITH(msk::ReadVtpFile(variant("huge_np.vtp", t)), Catch::Contains("huge_np.vtp:2:") && Catch::Contains("Points hold 2 values"));
  }
  SECTION("not PolyData, not a file") {
    CHECK_THROWS_WITH(msk::ReadVtpFile(variant("grid.vtp", "<VTKFile type=\"UnstructuredGrid\"></VTKFile>")), Catch::Contains("is not PolyData"));
    CHECK_THROWS_WITH(msk::ReadVtpFile(dir + "/none.vtp"), Catch::Contains("none.vtp: cannot open"));
  }
}
