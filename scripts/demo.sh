#!/usr/bin/env bash
# Builds everything and runs the demo: the RHI test scene rendered on every backend to PNG files.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FACET_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
export LIBGL_ALWAYS_SOFTWARE=1
export MESA_SHADER_CACHE_DIR="$build/mesa-shader-cache"
exec "$build/samples/facet-rhi-demo" --output-dir "$root/out" "$@"
