#!/usr/bin/env bash
# Installs missing packages, configures (once) and builds Facet with Ninja into build/ (or $FACET_BUILD_DIR).
# FACET_CMAKE_ARGS adds CMake options at configure time, e.g. FACET_CMAKE_ARGS=-DFACET_SANITIZE=ON.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FACET_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
if [ ! -f "$build/build.ninja" ] || [ -n "${FACET_CMAKE_ARGS:-}" ]; then
  # shellcheck disable=SC2086  # FACET_CMAKE_ARGS is a list of options
  cmake -S "$root" -B "$build" -G Ninja ${FACET_CMAKE_ARGS:-}
fi
ninja -C "$build" "$@"
