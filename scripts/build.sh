#!/usr/bin/env bash
# Configures (once) and builds Facet with Ninja into build/ (or $FACET_BUILD_DIR). Extra arguments go to
# CMake at configure time, e.g. scripts/build.sh -DFACET_SANITIZE=ON with FACET_BUILD_DIR=build-asan.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FACET_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
if [ ! -f "$build/build.ninja" ] || [ $# -gt 0 ]; then
  cmake -S "$root" -B "$build" -G Ninja "$@"
fi
ninja -C "$build"
