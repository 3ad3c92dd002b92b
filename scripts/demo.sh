#!/usr/bin/env bash
# Builds everything and runs the demo: facet-render draws the built-in procedural scene (every material kind;
# point, spot, directional, quad and ambient lights) with the blocks design on every backend, to PNG files
# under out/, and prints its timing summary. Extra arguments go to facet-render (see --help).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FACET_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh"
export LIBGL_ALWAYS_SOFTWARE=1
export MESA_SHADER_CACHE_DIR="$build/mesa-shader-cache"
mkdir -p "$root/out"
for backend in vulkan gl-egl gl-osmesa; do
  "$build/samples/facet-render/facet-render" --backend "$backend" --output "$root/out/facet-render-$backend.png" "$@"
done
