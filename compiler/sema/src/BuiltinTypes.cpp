// The builtin type names: scalars, vectors (`float3`), matrices (`float4x4`), and the resource types.
#include <cstring>
#include <deque>
#include <string>
#include <unordered_map>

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
    {"Optional", ResourceKind::Optional, true},
};

const ResourceSpelling* findResource(std::string_view name) {
    for (const ResourceSpelling& r : kResources)
        if (r.name == name) return &r;
    return nullptr;
}

/// What a builtin type name denotes, before a TypeContext makes the type.
struct BuiltinName {
    enum class Kind : uint8_t { Void, Scalar, Vector, Matrix, Resource } kind = Kind::Void;
    ScalarKind scalar = ScalarKind::Float;
    uint32_t rows = 0, cols = 0;
    ResourceKind resource = ResourceKind::Texture2D;
    bool defaultElement = false;  // a texture without `<T>`: float4
    bool depthElement = false;    // DepthTexture2D without `<T>`: float
};

/// Every builtin type name, spelled out once: every name the checker cannot find in a scope ends here
/// (`float3`, but also each intrinsic's name), so this is one hash lookup rather than a scan of prefixes.
const std::unordered_map<std::string_view, BuiltinName>& builtinNames() {
    static const std::unordered_map<std::string_view, BuiltinName> table = [] {
        std::unordered_map<std::string_view, BuiltinName> t;
        static std::deque<std::string> spellings;  // the table's keys point into these
        auto add = [&](std::string name, const BuiltinName& n) {
            spellings.push_back(std::move(name));
            t.emplace(spellings.back(), n);  // the first spelling of a name wins, as in the scan it replaces
        };
        add("void", {});
        for (const ScalarSpelling& s : kScalars) {
            std::string base(s.name);
            add(base, {BuiltinName::Kind::Scalar, s.kind});
            for (uint32_t a = 1; a <= 4; ++a) {
                add(base + char('0' + a), {BuiltinName::Kind::Vector, s.kind, a});
                for (uint32_t b = 1; b <= 4; ++b)
                    add(base + char('0' + a) + 'x' + char('0' + b), {BuiltinName::Kind::Matrix, s.kind, a, b});
            }
        }
        add("vector", {BuiltinName::Kind::Vector, ScalarKind::Float, 4});     // `vector` alone is float4
        add("matrix", {BuiltinName::Kind::Matrix, ScalarKind::Float, 4, 4});  // and `matrix` float4x4
        for (const ResourceSpelling& r : kResources) {
            bool texture = r.kind <= ResourceKind::RWTexture3D || r.kind == ResourceKind::Buffer ||
                           r.kind == ResourceKind::RWBuffer || isCombinedSampler(r.kind);
            // StructuredBuffer, ConstantBuffer, ParameterBlock need their <T>: no type by the name alone.
            if (!r.hasElement || texture) {
                BuiltinName n{BuiltinName::Kind::Resource};
                n.resource = r.kind;
                n.defaultElement = r.hasElement;
                n.depthElement = r.depth;
                add(std::string(r.name), n);
            }
        }
        return t;
    }();
    return table;
}

}  // namespace

Type* builtinTypeNamed(TypeContext& types, std::string_view name) {
    const auto& names = builtinNames();
    auto it = names.find(name);
    if (it == names.end()) return nullptr;
    const BuiltinName& n = it->second;
    switch (n.kind) {
        case BuiltinName::Kind::Void: return types.voidType();
        case BuiltinName::Kind::Scalar: return types.scalar(n.scalar);
        case BuiltinName::Kind::Vector: return types.vector(n.scalar, n.rows);
        case BuiltinName::Kind::Matrix: return types.matrix(n.scalar, n.rows, n.cols);
        case BuiltinName::Kind::Resource:
            if (!n.defaultElement) return types.resource(n.resource, nullptr);
            return types.resource(n.resource, n.depthElement ? types.floatType() : types.vector(ScalarKind::Float, 4));
    }
    return nullptr;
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
