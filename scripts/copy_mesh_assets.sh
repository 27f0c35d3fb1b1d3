#!/usr/bin/env bash
# Copies the meshes msk-view draws into the repository from the team's shared data folder
# (given as the argument): OpenSim's bone meshes (.vtp, the opensim-models collection's
# Geometry/ folder) into models/geometry/, and the Sawyer's link meshes (the files its URDF
# names as package://sawyer_description/meshes/...) into models/sawyer/meshes/. Run by hand
# when the meshes change; nothing at build, test or run time reads the shared folder.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -eq 1 ] || { echo "usage: scripts/copy_mesh_assets.sh SHARED_DATA_FOLDER" >&2; exit 2; }
bones="$1/reference/opensim-models/Geometry"
robot="$1/robots/sawyer/meshes"
for d in "$bones" "$robot"; do
  [ -d "$d" ] || { echo "copy_mesh_assets: error: no folder at $d" >&2; exit 2; }
done
mkdir -p "$here/models/geometry" "$here/models/sawyer/meshes"
cp "$bones"/*.vtp "$here/models/geometry/"
cp -r "$robot"/. "$here/models/sawyer/meshes/"
chmod -R u+w "$here/models/geometry" "$here/models/sawyer/meshes"
echo "copy_mesh_assets: $(ls "$here/models/geometry" | wc -l) bone meshes, $(find "$here/models/sawyer/meshes" -type f | wc -l) robot files" >&2
