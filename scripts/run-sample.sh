#!/usr/bin/env bash
# scripts/run-sample.sh — set up, build, and mesh a sample with ruppert-mesh.
#
# Installs what is missing (apt), builds into build/, then meshes
# Data/lake-like.poly (or Data/letter-a.poly) at a 25 degree bound into
# build/sample.vtu, prints the statistics (summary and JSON) and draws the
# mesh coloured by MinAngle into build/sample.png.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RUPPERT_BUILD_DIR:-$repo/build}"
"$repo/scripts/setup.sh"

sample="$repo/Data/lake-like.poly"
if [ ! -f "$sample" ]; then
  sample="$repo/Data/letter-a.poly"
fi

echo
echo "ruppert-mesh ${sample#"$repo"/} build/sample.vtu -q 25 --stats build/sample-stats.json"
"$build/bin/ruppert-mesh" "$sample" "$build/sample.vtu" -q 25 --stats "$build/sample-stats.json"
echo
cat "$build/sample-stats.json"
echo
echo "Mesh written to $build/sample.vtu (open it in ParaView: paraview $build/sample.vtu)"

# The picture: the mesh coloured by each triangle's smallest angle, rendered
# by pvpython under a virtual X server (Debian's ParaView renders through X).
echo
"$repo/Testing/xvfb-run-free.sh" -s "-screen 0 1280x1024x24" pvpython "$repo/scripts/render-mesh.py" \
  "$build/sample.vtu" "$build/sample.png"
