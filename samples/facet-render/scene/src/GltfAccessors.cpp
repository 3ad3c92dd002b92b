// Accessor validation and decoding. All offsets are computed in uint64_t: counts are at most 2^31 and strides
// at most 255, so no product can overflow.
#include "GltfAccessors.h"

#include <algorithm>
#include <cstring>

namespace facet::render {

namespace {

const char* typeName(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
    }
}

const char* componentName(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an unknown component type";
    }
}

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
    }
}

int componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

// One component as float, normalized integers mapped to [0, 1] or [-1, 1] as the spec's formulas say.
float decodeComponent(const uint8_t* p, int componentType, bool normalized) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t v; std::memcpy(&v, p, 1);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v; std::memcpy(&v, p, 2);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v; std::memcpy(&v, p, 2);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v; std::memcpy(&v, p, 4);
        return float(v);
    }
    default: {
        float v; std::memcpy(&v, p, 4);
        return v;
    }
    }
}

uint32_t decodeIndex(const uint8_t* p, int componentType) {
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
    if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) { uint16_t v; std::memcpy(&v, p, 2); return v; }
    uint32_t v; std::memcpy(&v, p, 4);
    return v;
}

// A validated view of `count` elements of `elementSize` bytes, `stride` apart, starting at `data`.
struct ElementSpan {
    const uint8_t* data = nullptr;
    uint64_t stride = 0;
};

// Checks bufferView `view` and the range [offset, offset + (count-1)*stride + elementSize) inside it.
Result<ElementSpan> spanOf(const tinygltf::Model& model, int view, uint64_t offset, uint64_t count,
                           uint64_t elementSize, bool allowStride, const std::string& what) {
    if (view < 0 || size_t(view) >= model.bufferViews.size())
        return makeError(what + " names bufferView " + std::to_string(view) + ", which does not exist (" +
                         std::to_string(model.bufferViews.size()) + " bufferViews)");
    const tinygltf::BufferView& bv = model.bufferViews[size_t(view)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size())
        return makeError("bufferView " + std::to_string(view) + " names buffer " + std::to_string(bv.buffer) +
                         ", which does not exist");
    const tinygltf::Buffer& buffer = model.buffers[size_t(bv.buffer)];
    if (uint64_t(bv.byteOffset) + bv.byteLength > buffer.data.size())
        return makeError("bufferView " + std::to_string(view) + " bytes [" + std::to_string(bv.byteOffset) + ", " +
                         std::to_string(uint64_t(bv.byteOffset) + bv.byteLength) + ") run past the end of buffer " +
                         std::to_string(bv.buffer) + " (" + std::to_string(buffer.data.size()) + " bytes)");
    uint64_t stride = elementSize;
    if (allowStride && bv.byteStride != 0) {
        if (bv.byteStride < elementSize || bv.byteStride > 252)
            return makeError("bufferView " + std::to_string(view) + " byteStride " + std::to_string(bv.byteStride) +
                             " is outside [" + std::to_string(elementSize) + ", 252]");
        stride = bv.byteStride;
    }
    if (count == 0) return ElementSpan{buffer.data.data() + bv.byteOffset, stride};
    uint64_t end = offset + (count - 1) * stride + elementSize;
    if (end > bv.byteLength)
        return makeError(what + " needs bytes [" + std::to_string(offset) + ", " + std::to_string(end) +
                         ") of bufferView " + std::to_string(view) + ", which has " + std::to_string(bv.byteLength));
    return ElementSpan{buffer.data.data() + bv.byteOffset + offset, stride};
}

Result<const tinygltf::Accessor*> accessorAt(const tinygltf::Model& model, int index) {
    if (index < 0 || size_t(index) >= model.accessors.size())
        return makeError("accessor " + std::to_string(index) + " does not exist (" +
                         std::to_string(model.accessors.size()) + " accessors)");
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    if (a.count > kMaxAccessorCount)
        return makeError("accessor " + std::to_string(index) + " count " + std::to_string(a.count) +
                         " exceeds the supported " + std::to_string(kMaxAccessorCount));
    return &a;
}

// Applies a sparse accessor's substitutions to already decoded (or zero) values.
Status applySparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int index, int components,
                   std::vector<float>& values) {
    const auto& sparse = a.sparse;
    std::string what = "accessor " + std::to_string(index) + " sparse";
    if (sparse.count < 0 || size_t(sparse.count) > a.count)
        return makeError(what + " count " + std::to_string(sparse.count) + " exceeds the accessor's count " +
                         std::to_string(a.count));
    int indexType = sparse.indices.componentType;
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return makeError(what + " indices have component type " + std::string(componentName(indexType)));
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
        return makeError(what + " has a negative byteOffset");
    uint64_t elementSize = uint64_t(componentSize(a.componentType)) * components;
    auto indices = spanOf(model, sparse.indices.bufferView, uint64_t(sparse.indices.byteOffset), uint64_t(sparse.count),
                          uint64_t(componentSize(indexType)), false, what + " indices");
    FACET_TRY(indices);
    auto vals = spanOf(model, sparse.values.bufferView, uint64_t(sparse.values.byteOffset), uint64_t(sparse.count),
                       elementSize, false, what + " values");
    FACET_TRY(vals);
    for (int i = 0; i < sparse.count; ++i) {
        uint32_t target = decodeIndex(indices->data + uint64_t(i) * indices->stride, indexType);
        if (target >= a.count)
            return makeError(what + " index " + std::to_string(target) + " is not below the accessor's count " +
                             std::to_string(a.count));
        for (int c = 0; c < components; ++c)
            values[size_t(target) * components + c] =
                decodeComponent(vals->data + uint64_t(i) * elementSize + uint64_t(c) * componentSize(a.componentType),
                                a.componentType, a.normalized);
    }
    return Status::success();
}

}  // namespace

std::string describeAccessorType(int type, int componentType, bool normalized) {
    return std::string(typeName(type)) + " of " + (normalized ? "normalized " : "") + componentName(componentType);
}

Result<FloatArray> readFloatAccessor(const tinygltf::Model& model, int index, const AccessorRule& rule) {
    auto found = accessorAt(model, index);
    FACET_TRY(found);
    const tinygltf::Accessor& a = **found;
    bool typeOk = std::find(rule.types.begin(), rule.types.end(), a.type) != rule.types.end();
    bool componentOk =
        std::find(rule.componentTypes.begin(), rule.componentTypes.end(), a.componentType) != rule.componentTypes.end() &&
        (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a.normalized);
    if (!typeOk || !componentOk) {
        std::string allowed;
        for (int t : rule.types)
            for (int c : rule.componentTypes)
                allowed += (allowed.empty() ? "" : " or ") + describeAccessorType(t, c, c != TINYGLTF_COMPONENT_TYPE_FLOAT);
        return makeError("accessor " + std::to_string(index) + " is " +
                         describeAccessorType(a.type, a.componentType, a.normalized) + ", must be " + allowed);
    }
    FloatArray out;
    out.components = componentCount(a.type);
    out.count = a.count;
    out.values.assign(a.count * size_t(out.components), 0.0f);
    int size = componentSize(a.componentType);
    if (a.bufferView >= 0) {
        uint64_t elementSize = uint64_t(size) * out.components;
        auto span = spanOf(model, a.bufferView, a.byteOffset, a.count, elementSize, true,
                           "accessor " + std::to_string(index));
        FACET_TRY(span);
        for (size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < out.components; ++c)
                out.values[i * out.components + c] =
                    decodeComponent(span->data + i * span->stride + uint64_t(c) * size, a.componentType, a.normalized);
    }
    // Without a bufferView the accessor is all zeros (spec), possibly with sparse substitutions.
    if (a.sparse.isSparse) FACET_TRY(applySparse(model, a, index, out.components, out.values));
    return out;
}

Result<std::vector<uint32_t>> readIndexAccessor(const tinygltf::Model& model, int index) {
    auto found = accessorAt(model, index);
    FACET_TRY(found);
    const tinygltf::Accessor& a = **found;
    int ct = a.componentType;
    if (a.type != TINYGLTF_TYPE_SCALAR ||
        (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        return makeError("index accessor " + std::to_string(index) + " is " + describeAccessorType(a.type, ct, a.normalized) +
                         ", must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    if (a.sparse.isSparse) return makeError("index accessor " + std::to_string(index) + " is sparse (not supported)");
    if (a.bufferView < 0) return makeError("index accessor " + std::to_string(index) + " has no bufferView");
    auto span = spanOf(model, a.bufferView, a.byteOffset, a.count, uint64_t(componentSize(ct)), false,
                       "index accessor " + std::to_string(index));
    FACET_TRY(span);
    std::vector<uint32_t> out(a.count);
    for (size_t i = 0; i < a.count; ++i) out[i] = decodeIndex(span->data + i * span->stride, ct);
    return out;
}

}  // namespace facet::render
