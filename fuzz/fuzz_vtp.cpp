// VTK PolyData meshes (.vtp): parse every layout (ASCII, base64, zlib blocks, appended), then use
// what was read as msk-view does (the triangles index the points, normals per point).
#include "fuzz_input.hpp"
#include "msk/core/error.hpp"
#include "msk/io/vtp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const msk::TriangleMesh m = msk::ParseVtp("fuzz.vtp", fuzz::Text(data, size));
    float sum = 0;
    for (const auto& t : m.triangles)
      for (std::uint32_t i : t) sum += m.positions.at(i).x() + m.normals.at(i).y();
    (void)sum;
  } catch (const msk::ParseError&) {
  }
  return 0;
}
