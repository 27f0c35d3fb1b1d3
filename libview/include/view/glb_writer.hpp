#pragma once
/// @file
/// Writes a Scene as binary glTF 2.0 (.glb: a 12-byte header, a JSON chunk and a BIN chunk,
/// glTF 2.0 §4.4). Our own writer rather than assimp's glTF2 exporter: the exporter builds its
/// file from an aiScene, which cannot hold a material's per-frame values (the activations) and
/// writes node animation only through aiNodeAnim keys duplicated per channel; here every
/// channel shares one time accessor and the file is written in one pass. Positions, normals
/// and keys are float32, indices uint32, each accessor with the min/max glTF requires.

#include <string>

#include "view/scene.hpp"

namespace view {

struct GlbSummary {
  std::size_t bytes = 0;       ///< file size
  std::size_t json_bytes = 0;  ///< JSON chunk size
  int accessors = 0;
};

/// Writes atomically (a temporary file renamed into place); throws std::runtime_error naming
/// the path on an I/O failure and std::invalid_argument on an inconsistent scene (a track
/// whose length is not frames × width, a node whose parent does not precede it).
GlbSummary WriteGlb(const Scene& scene, const std::string& path);

}  // namespace view
