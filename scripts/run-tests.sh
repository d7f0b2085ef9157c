#!/usr/bin/env bash
# scripts/run-tests.sh — set up, build, and run the whole ctest suite.
#
# Installs what is missing (apt), builds into build/, runs every test;
# the exit status is non-zero when anything fails.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RUPPERT_BUILD_DIR:-$repo/build}"
"$repo/scripts/setup.sh"

cd "$build"
ctest --output-on-failure -j "${RUPPERT_JOBS:-2}"
