#!/usr/bin/env bash
# Installs the Debian 12 packages Facet needs, only when one is missing, so a second run is quick and needs
# no network. Run as root (or through sudo when it exists).
set -euo pipefail

packages=(
  cmake g++ ninja-build pkg-config ccache
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-dev glslang-tools spirv-tools
  libosmesa6-dev libegl-dev libegl-mesa0 libgl-dev libgl1-mesa-dri libglx-mesa0
  libglm-dev libglfw3-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libgtest-dev
  xvfb xauth python3 assimp-testmodels
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
