#pragma once
// Where the tests find third-party glTF files and write their own.
#include <string>

namespace facet::render {

/// assimp-testmodels' glTF 2.0 directory (installed by scripts/install-deps.sh).
inline constexpr const char* kAssimpGltfDir = "/usr/share/assimp/models/glTF2";

/// The absolute path of a file under kAssimpGltfDir; adds a test failure (not a skip) when it is missing.
std::string assimpModel(const std::string& relative);

/// A directory inside the build tree for files the tests write (created on demand).
std::string scratchDir();

}  // namespace facet::render
