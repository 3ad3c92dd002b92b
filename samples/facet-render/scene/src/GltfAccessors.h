#pragma once
// Bounds-checked reading of glTF accessors (tinygltf checks almost none of this): every index, byte range,
// stride, component type, element type and sparse substitution is validated before a byte is read.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "facet/common/Result.h"

namespace facet::render {

/// What an attribute accessor may be: allowed element types (TINYGLTF_TYPE_*) and component types
/// (TINYGLTF_COMPONENT_TYPE_*; integer types only when normalized).
struct AccessorRule {
    std::initializer_list<int> types;           ///< e.g. {TINYGLTF_TYPE_VEC3}
    std::initializer_list<int> componentTypes;  ///< e.g. {TINYGLTF_COMPONENT_TYPE_FLOAT}
};

/// Accessor elements converted to float, `components` floats per element, count elements.
struct FloatArray {
    std::vector<float> values;  ///< count * components
    size_t count = 0;           ///< elements
    int components = 0;         ///< floats per element
};

/// Largest accessor element count accepted; keeps memory bounded for accessors without a bufferView.
inline constexpr size_t kMaxAccessorCount = size_t(1) << 26;

/// Reads a vertex attribute accessor after checking it against rule. Errors are "what" only; the caller
/// adds the context (mesh, primitive, attribute).
Result<FloatArray> readFloatAccessor(const tinygltf::Model& model, int accessor, const AccessorRule& rule);

/// Reads an index accessor (SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT).
Result<std::vector<uint32_t>> readIndexAccessor(const tinygltf::Model& model, int accessor);

/// "VEC3 of FLOAT" style description of an accessor's element, for messages.
std::string describeAccessorType(int type, int componentType, bool normalized);

}  // namespace facet::render
