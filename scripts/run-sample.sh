#!/usr/bin/env bash
# scripts/run-sample.sh — set up, build, and mesh a sample with ruppert-mesh.
#
# Installs what is missing (apt), builds into build/, then meshes
# Data/lake-like.poly (or Data/letter-a.poly) at a 25 degree bound into
# build/sample.vtu and prints the statistics (summary and JSON).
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
