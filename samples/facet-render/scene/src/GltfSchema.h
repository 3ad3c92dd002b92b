#pragma once
// A structural check of glTF JSON against the parts of the glTF 2.0 schema the loader reads: the type of
// every known property, required properties, array lengths and integer ranges. tinygltf silently ignores a
// property of the wrong type; this turns that into an error before tinygltf parses the text.
#include <nlohmann/json.hpp>

#include "facet/common/Result.h"

namespace facet::render {

/// Checks property types and required members. Errors name the JSON path, e.g.
/// "'meshes[0].primitives' must be an array (got object)".
Status checkGltfSchema(const nlohmann::json& root);

/// Checks that every image stored in a bufferView lies inside its buffer's byteLength (tinygltf reads those
/// bytes without a bounds check). Run after checkGltfSchema.
Status checkImageBufferViews(const nlohmann::json& root);

}  // namespace facet::render
