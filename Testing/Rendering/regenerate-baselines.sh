#!/usr/bin/env bash
# Testing/Rendering/regenerate-baselines.sh — redraw the two baseline pictures
# after a change meant to change them (the mesher's output, a scene):
#   Testing/Rendering/RuppertMeshLetterA.png  (Rendering.RuppertMeshLetterA)
#   Testing/GUI/RuppertMeshFromMenu.png       (GUI.RuppertMeshFromMenu)
#
#   Testing/Rendering/regenerate-baselines.sh [BUILD_DIR]    (default: build)
#
# Look at both pictures before committing them.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "${1:-$repo/build}" && pwd)"
plugins="$build/lib/paraview-5.11/plugins"
if [ ! -f "$plugins/RuppertMesh/RuppertMesh.so" ]; then
  echo "regenerate-baselines.sh: no $plugins/RuppertMesh/RuppertMesh.so: build first" >&2
  exit 1
fi
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24")

# The pvpython picture: the script writes it itself.
"${xvfb[@]}" pvpython "$repo/Testing/Rendering/RenderRuppertMesh.py" \
  --plugin "$plugins/RuppertMesh/RuppertMesh.so" --data "$repo/Data/letter-a.poly" \
  --baseline "$repo/Testing/Rendering/RuppertMeshLetterA.png" --regenerate

# The GUI picture: paraview finds no baseline in an empty directory, reports
# that and writes the picture it took into its test directory.
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
mkdir "$scratch/baselines" "$scratch/pictures"
PV_PLUGIN_PATH="$plugins" "${xvfb[@]}" paraview --dr \
  "--data-directory=$repo/Data" "--baseline-directory=$scratch/baselines" \
  "--test-directory=$scratch/pictures" \
  "--test-script=$repo/Testing/GUI/RuppertMeshFromMenu.xml" --exit >"$scratch/paraview.log" 2>&1 || true
if [ ! -f "$scratch/pictures/RuppertMeshFromMenu.png" ]; then
  cat "$scratch/paraview.log" >&2
  echo "regenerate-baselines.sh: paraview took no picture (log above)" >&2
  exit 1
fi
cp "$scratch/pictures/RuppertMeshFromMenu.png" "$repo/Testing/GUI/RuppertMeshFromMenu.png"
echo "baseline written to $repo/Testing/GUI/RuppertMeshFromMenu.png"
