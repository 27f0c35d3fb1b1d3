#pragma once
/// @file
/// OpenSim's bone meshes: VTK XML PolyData (.vtp), the format a model's `<mesh_file>` names.
/// Data arrays may be ASCII, inline binary (base64, optionally zlib-compressed in VTK's block
/// layout, with UInt32 or UInt64 headers) or in an appended section (raw or base64). Polygons
/// and triangle strips are triangulated (fans and alternating strips), so that the result is a
/// plain triangle list in the mesh's own frame.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace msk {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;          ///< m, in the mesh's frame
  std::vector<Eigen::Vector3f> normals;            ///< per position (unit), or empty when the file has none
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into positions, counter-clockwise seen from outside
};

/// Reads a .vtp file; throws msk::ParseError naming the file, the line of the offending
/// element and what is wrong (unknown format, truncated or corrupt data, indices out of range).
TriangleMesh ReadVtpFile(const std::string& path);
/// The same from the file's bytes; `name` is what errors call the file.
TriangleMesh ParseVtp(const std::string& name, std::string content);

/// Per-vertex normals as the area-weighted mean of the adjacent triangles' normals.
void ComputeVertexNormals(TriangleMesh& mesh);

}  // namespace msk
