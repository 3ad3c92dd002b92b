#!/usr/bin/env bash
# Builds everything and runs the whole test suite with ctest (2 jobs). FACET_BACKENDS restricts the GPU tests
# to some backends (default: vulkan,gl-egl,gl-osmesa); extra arguments go to ctest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FACET_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
cd "$build"
ctest --output-on-failure -j "${FACET_TEST_JOBS:-2}" "$@"
