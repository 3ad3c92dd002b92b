// The builtin type names: scalars, vectors (`float3`), matrices (`float4x4`), and the resource types.
#include <cstring>

#include "facet/compiler/sema/Builtins.h"

namespace facet::compiler::sema {

namespace {

struct ScalarSpelling {
    std::string_view name;
    ScalarKind kind;
};

// Longest spellings first where one is a prefix of another (`uint64_t` before `uint`).
// The sized names (`int16_t`, `float32_t3`, `float16_t3x2`) take vector and matrix dimensions as the short
// names do.
constexpr ScalarSpelling kScalars[] = {
    {"bool", ScalarKind::Bool},         {"int64_t", ScalarKind::Int64},     {"uint64_t", ScalarKind::UInt64},
    {"int32_t", ScalarKind::Int},       {"uint32_t", ScalarKind::UInt},     {"int16_t", ScalarKind::Int16},
    {"uint16_t", ScalarKind::UInt16},   {"int8_t", ScalarKind::Int8},       {"uint8_t", ScalarKind::UInt8},
    {"int", ScalarKind::Int},           {"uint", ScalarKind::UInt},         {"dword", ScalarKind::UInt},
    {"half", ScalarKind::Half},         {"float16_t", ScalarKind::Half},    {"float32_t", ScalarKind::Float},
    {"float64_t", ScalarKind::Double},  {"float", ScalarKind::Float},       {"double", ScalarKind::Double},
    {"min16float", ScalarKind::Half},   {"min16int", ScalarKind::Int},      {"min16uint", ScalarKind::UInt},
};

struct ResourceSpelling {
    std::string_view name;
    ResourceKind kind;
    bool hasElement;     // takes `<T>` (defaulting to float4 for textures)
    bool depth = false;  // DepthTexture2D...: a texture whose element defaults to float (its depth)
};

constexpr ResourceSpelling kResources[] = {
    {"Texture1D", ResourceKind::Texture1D, true},
    {"Texture1DArray", ResourceKind::Texture1DArray, true},
    {"Texture2D", ResourceKind::Texture2D, true},
    {"Texture2DArray", ResourceKind::Texture2DArray, true},
    {"Texture3D", ResourceKind::Texture3D, true},
    {"TextureCube", ResourceKind::TextureCube, true},
    {"TextureCubeArray", ResourceKind::TextureCubeArray, true},
    {"RWTexture1D", ResourceKind::RWTexture1D, true},
    {"RWTexture1DArray", ResourceKind::RWTexture1DArray, true},
    {"RWTexture2D", ResourceKind::RWTexture2D, true},
    {"RWTexture2DArray", ResourceKind::RWTexture2DArray, true},
    {"RWTexture3D", ResourceKind::RWTexture3D, true},
    {"SamplerState", ResourceKind::SamplerState, false},
    {"SamplerComparisonState", ResourceKind::SamplerComparisonState, false},
    {"StructuredBuffer", ResourceKind::StructuredBuffer, true},
    {"RWStructuredBuffer", ResourceKind::RWStructuredBuffer, true},
    {"ByteAddressBuffer", ResourceKind::ByteAddressBuffer, false},
    {"RWByteAddressBuffer", ResourceKind::RWByteAddressBuffer, false},
    {"Buffer", ResourceKind::Buffer, true},
    {"RWBuffer", ResourceKind::RWBuffer, true},
    {"ConstantBuffer", ResourceKind::ConstantBuffer, true},
    {"ParameterBlock", ResourceKind::ParameterBlock, true},
    {"string", ResourceKind::String, false},
    // Combined texture-samplers (Slang's Sampler2D<T = float4>: a texture and a sampler in one binding).
    {"Sampler1D", ResourceKind::Sampler1D, true},
    {"Sampler1DArray", ResourceKind::Sampler1DArray, true},
    {"Sampler2D", ResourceKind::Sampler2D, true},
    {"Sampler2DArray", ResourceKind::Sampler2DArray, true},
    {"Sampler3D", ResourceKind::Sampler3D, true},
    {"SamplerCube", ResourceKind::SamplerCube, true},
    {"SamplerCubeArray", ResourceKind::SamplerCubeArray, true},
    // Depth textures (Slang's DepthTexture2D<T = float>): sampled textures of depth, compared with
    // SampleCmp through a SamplerComparisonState; on these targets the texture of the same shape.
    {"DepthTexture1D", ResourceKind::Texture1D, true, true},
    {"DepthTexture1DArray", ResourceKind::Texture1DArray, true, true},
    {"DepthTexture2D", ResourceKind::Texture2D, true, true},
    {"DepthTexture2DArray", ResourceKind::Texture2DArray, true, true},
    {"DepthTextureCube", ResourceKind::TextureCube, true, true},
    {"DepthTextureCubeArray", ResourceKind::TextureCubeArray, true, true},
    {"RaytracingAccelerationStructure", ResourceKind::RaytracingAccelerationStructure, false},
};

const ResourceSpelling* findResource(std::string_view name) {
    for (const ResourceSpelling& r : kResources)
        if (r.name == name) return &r;
    return nullptr;
}

// Parses the digits of `float3` / `float4x4` after the scalar prefix; each dimension is 1 to 4.
bool parseDims(std::string_view rest, uint32_t& a, uint32_t& b, bool& isMatrix) {
    auto dim = [](char c) { return c >= '1' && c <= '4'; };
    if (rest.size() == 1 && dim(rest[0])) {
        a = uint32_t(rest[0] - '0');
        isMatrix = false;
        return true;
    }
    if (rest.size() == 3 && dim(rest[0]) && rest[1] == 'x' && dim(rest[2])) {
        a = uint32_t(rest[0] - '0');
        b = uint32_t(rest[2] - '0');
        isMatrix = true;
        return true;
    }
    return false;
}

}  // namespace

Type* builtinTypeNamed(TypeContext& types, std::string_view name) {
    if (name == "void") return types.voidType();
    for (const ScalarSpelling& s : kScalars) {
        if (name.substr(0, s.name.size()) != s.name) continue;
        std::string_view rest = name.substr(s.name.size());
        if (rest.empty()) return types.scalar(s.kind);
        uint32_t a = 0, b = 0;
        bool isMatrix = false;
        if (!parseDims(rest, a, b, isMatrix)) continue;
        return isMatrix ? types.matrix(s.kind, a, b) : types.vector(s.kind, a);
    }
    if (name == "vector") return types.vector(ScalarKind::Float, 4);     // `vector` alone is float4
    if (name == "matrix") return types.matrix(ScalarKind::Float, 4, 4);  // and `matrix` float4x4
    if (const ResourceSpelling* r = findResource(name)) {
        bool texture = r->kind <= ResourceKind::RWTexture3D || r->kind == ResourceKind::Buffer ||
                       r->kind == ResourceKind::RWBuffer || isCombinedSampler(r->kind);
        if (!r->hasElement) return types.resource(r->kind, nullptr);
        if (r->depth) return types.resource(r->kind, types.floatType());
        if (texture) return types.resource(r->kind, types.vector(ScalarKind::Float, 4));
    }
    return nullptr;  // StructuredBuffer, ConstantBuffer, ParameterBlock need their <T>
}

BuiltinGeneric builtinGenericNamed(std::string_view name, ResourceKind& resource) {
    if (name == "vector") return BuiltinGeneric::Vector;
    if (name == "matrix") return BuiltinGeneric::Matrix;
    if (const ResourceSpelling* r = findResource(name))
        if (r->hasElement) {
            resource = r->kind;
            return BuiltinGeneric::Resource;
        }
    return BuiltinGeneric::None;
}

bool isBlockResource(ResourceKind kind) {
    return kind == ResourceKind::ConstantBuffer || kind == ResourceKind::ParameterBlock;
}

bool isRWResource(ResourceKind kind) {
    switch (kind) {
        case ResourceKind::RWTexture1D:
        case ResourceKind::RWTexture1DArray:
        case ResourceKind::RWTexture2D:
        case ResourceKind::RWTexture2DArray:
        case ResourceKind::RWTexture3D:
        case ResourceKind::RWStructuredBuffer:
        case ResourceKind::RWByteAddressBuffer:
        case ResourceKind::RWBuffer: return true;
        default: return false;
    }
}

}  // namespace facet::compiler::sema
