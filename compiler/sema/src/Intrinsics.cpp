// The intrinsic functions (a table of signature patterns) and the methods of the resource types.
#include <algorithm>
#include <unordered_map>

#include "facet/compiler/sema/Builtins.h"

namespace facet::compiler::sema {

using ast::TypeKind;
using P = IntrinsicPattern;
using E = ElementClass;

namespace {

constexpr Intrinsic kIntrinsics[] = {
    // Elementwise float functions.
    {"sin", P::Map1, E::Float}, {"cos", P::Map1, E::Float}, {"tan", P::Map1, E::Float},
    {"asin", P::Map1, E::Float}, {"acos", P::Map1, E::Float}, {"atan", P::Map1, E::Float},
    {"sinh", P::Map1, E::Float}, {"cosh", P::Map1, E::Float}, {"tanh", P::Map1, E::Float},
    {"exp", P::Map1, E::Float}, {"exp2", P::Map1, E::Float}, {"log", P::Map1, E::Float},
    {"log2", P::Map1, E::Float}, {"log10", P::Map1, E::Float}, {"sqrt", P::Map1, E::Float},
    {"rsqrt", P::Map1, E::Float}, {"floor", P::Map1, E::Float}, {"ceil", P::Map1, E::Float},
    {"frac", P::Map1, E::Float}, {"round", P::Map1, E::Float}, {"trunc", P::Map1, E::Float},
    {"saturate", P::Map1, E::Float}, {"radians", P::Map1, E::Float}, {"degrees", P::Map1, E::Float},
    {"rcp", P::Map1, E::Float}, {"ddx", P::Map1, E::Float}, {"ddy", P::Map1, E::Float},
    {"ddx_fine", P::Map1, E::Float}, {"ddy_fine", P::Map1, E::Float}, {"ddx_coarse", P::Map1, E::Float},
    {"ddy_coarse", P::Map1, E::Float}, {"fwidth", P::Map1, E::Float},
    {"abs", P::Map1, E::Numeric},
    {"pow", P::Map2, E::Float}, {"fmod", P::Map2, E::Float}, {"step", P::Map2, E::Float},
    {"atan2", P::Map2, E::Float}, {"ldexp", P::Map2, E::Float},
    {"min", P::Map2, E::Numeric}, {"max", P::Map2, E::Numeric},
    {"lerp", P::Map3, E::Float}, {"smoothstep", P::Map3, E::Float}, {"clamp", P::Map3, E::Numeric},
    {"mad", P::Map3, E::Numeric}, {"fma", P::Map3, E::Float},
    {"sign", P::ToIntMap1, E::Numeric},
    {"any", P::ToBool1, E::Any}, {"all", P::ToBool1, E::Any},
    {"isnan", P::ToBoolMap1, E::Float}, {"isinf", P::ToBoolMap1, E::Float}, {"isfinite", P::ToBoolMap1, E::Float},
    {"asfloat", P::Reinterpret, E::Numeric, ScalarKind::Float},
    {"asint", P::Reinterpret, E::Numeric, ScalarKind::Int},
    {"asuint", P::Reinterpret, E::Numeric, ScalarKind::UInt},
    // Half-precision packing: the same shape with the other element (f32tof16's result is in the low bits).
    {"f32tof16", P::Reinterpret, E::Float, ScalarKind::UInt},
    {"f16tof32", P::Reinterpret, E::Integer, ScalarKind::Float},
    // Geometry and linear algebra.
    {"length", P::VecToScalar, E::Float}, {"dot", P::Vec2ToScalar, E::Numeric},
    {"distance", P::Vec2ToScalar, E::Float}, {"normalize", P::VecToVec, E::Float},
    {"faceforward", P::Map3, E::Float}, {"reflect", P::Vec2ToVec, E::Float}, {"refract", P::Refract, E::Float}, {"cross", P::Cross, E::Float},
    {"transpose", P::Transpose, E::Any}, {"determinant", P::Determinant, E::Float}, {"mul", P::Mul, E::Numeric},
    // Bits.
    {"countbits", P::Map1, E::Integer}, {"reversebits", P::Map1, E::Integer},
    {"firstbithigh", P::Map1, E::Integer}, {"firstbitlow", P::Map1, E::Integer},
    // Atomics on groupshared or RW resource elements.
    {"InterlockedAdd", P::Interlocked, E::Integer}, {"InterlockedMin", P::Interlocked, E::Integer},
    {"InterlockedMax", P::Interlocked, E::Integer}, {"InterlockedAnd", P::Interlocked, E::Integer},
    {"InterlockedOr", P::Interlocked, E::Integer}, {"InterlockedXor", P::Interlocked, E::Integer},
    {"InterlockedExchange", P::Interlocked, E::Integer},
    {"InterlockedCompareExchange", P::Interlocked3, E::Integer},
    {"InterlockedCompareStore", P::Interlocked, E::Integer},  // (dest, compare, value): no original
    // Barriers and pixel shader kills.
    {"GroupMemoryBarrier", P::Barrier, E::Any}, {"GroupMemoryBarrierWithGroupSync", P::Barrier, E::Any},
    {"DeviceMemoryBarrier", P::Barrier, E::Any}, {"DeviceMemoryBarrierWithGroupSync", P::Barrier, E::Any},
    {"AllMemoryBarrier", P::Barrier, E::Any}, {"AllMemoryBarrierWithGroupSync", P::Barrier, E::Any},
    {"clip", P::Clip, E::Float},
    // More of HLSL's library.
    {"select", P::Select, E::Any}, {"asdouble", P::AsDouble, E::Integer}, {"dst", P::Dst, E::Float},
    {"lit", P::Lit, E::Float}, {"NonUniformResourceIndex", P::Map1, E::Integer},
    {"detach", P::Map1, E::Any},  // autodiff: the value without its derivative (nothing to drop here)
    // Wave (subgroup) operations: GL_KHR_shader_subgroup_* in the GLSL, GroupNonUniform in SPIR-V.
    {"WaveGetLaneCount", P::LaneUInt, E::Any}, {"WaveGetLaneIndex", P::LaneUInt, E::Any},
    {"WaveIsFirstLane", P::LaneBool, E::Any},
    {"WaveActiveSum", P::Map1, E::Numeric}, {"WaveActiveProduct", P::Map1, E::Numeric},
    {"WaveActiveMin", P::Map1, E::Numeric}, {"WaveActiveMax", P::Map1, E::Numeric},
    {"WaveActiveBitAnd", P::Map1, E::Integer}, {"WaveActiveBitOr", P::Map1, E::Integer},
    {"WaveActiveBitXor", P::Map1, E::Integer},
    {"WaveActiveAllTrue", P::BoolToBool, E::Any}, {"WaveActiveAnyTrue", P::BoolToBool, E::Any},
    {"WaveActiveAllEqual", P::ScalarToBool, E::Any},
    {"WaveActiveCountBits", P::BoolToUInt, E::Any}, {"WavePrefixCountBits", P::BoolToUInt, E::Any},
    {"WaveActiveBallot", P::Ballot, E::Any},
    {"WaveReadLaneFirst", P::Map1, E::Any}, {"WaveReadLaneAt", P::ReadLane, E::Any},
    {"WavePrefixSum", P::Map1, E::Numeric}, {"WavePrefixProduct", P::Map1, E::Numeric},
    {"QuadReadAcrossX", P::Map1, E::Any}, {"QuadReadAcrossY", P::Map1, E::Any},
    {"QuadReadAcrossDiagonal", P::Map1, E::Any}, {"QuadReadLaneAt", P::ReadLane, E::Any},
};

bool numeric(const Type* t) { return t->isNumericShape(); }

// The element all arguments unify to under `cls`, HLSL style: the widest of them (bool counts as int for
// arithmetic); for Float a non-float argument contributes float. False when an argument's element is not
// allowed (an integer function given floats).
bool unifyElement(const std::vector<Type*>& args, ElementClass cls, ScalarKind& out) {
    int best = -1;
    for (const Type* a : args) {
        ScalarKind k = a->scalar;
        if (cls == E::Float && !isFloatScalar(k)) k = ScalarKind::Float;
        if (cls == E::Integer && isFloatScalar(k)) return false;
        if ((cls == E::Numeric || cls == E::Integer) && k == ScalarKind::Bool) k = ScalarKind::Int;
        best = std::max(best, int(k));
    }
    out = best < 0 ? ScalarKind::Float : ScalarKind(best);
    return true;
}

// The common shape of elementwise arguments: the matrix or the vector among them (scalars splat). Vectors
// of different sizes truncate to the smallest, as HLSL does (with a warning HLSL compilers print; we accept).
bool unifyShape(const std::vector<Type*>& args, Type*& shape) {
    shape = nullptr;
    for (Type* a : args) {
        if (a->kind == TypeKind::Scalar) continue;
        if (shape == nullptr) {
            shape = a;
            continue;
        }
        if (a->kind != shape->kind) return false;
        if (a->hasSymbolicDims() || shape->hasSymbolicDims()) {
            if (!a->sameShape(shape)) return false;
            continue;
        }
        if (a->kind == TypeKind::Matrix && (a->rows != shape->rows || a->cols != shape->cols)) return false;
        if (a->kind == TypeKind::Vector && a->cols < shape->cols) shape = a;
    }
    if (shape == nullptr) shape = args[0];
    return true;
}

}  // namespace

const Intrinsic* findIntrinsic(std::string_view name) {
    // Every name no scope declares is asked for: one hash lookup, not a scan of the table.
    static const std::unordered_map<std::string_view, const Intrinsic*> byName = [] {
        std::unordered_map<std::string_view, const Intrinsic*> m;
        for (const Intrinsic& i : kIntrinsics) m.emplace(i.name, &i);  // the first entry of a name wins
        return m;
    }();
    auto it = byName.find(name);
    return it == byName.end() ? nullptr : it->second;
}

Type* resolveIntrinsic(TypeContext& types, const Intrinsic& in, const std::vector<Type*>& args,
                       std::vector<Type*>& params) {
    params.clear();
    auto arity = [&](size_t n) { return args.size() == n; };
    for (Type* a : args)
        if (a->isError()) return types.errorType();
    auto isBoolScalar = [&](size_t i) { return args[i]->kind == TypeKind::Scalar && args[i]->scalar == ScalarKind::Bool; };
    switch (in.pattern) {
        case P::Barrier: return arity(0) ? types.voidType() : nullptr;
        case P::LaneUInt: return arity(0) ? types.uintType() : nullptr;
        case P::LaneBool: return arity(0) ? types.boolType() : nullptr;
        case P::BoolToBool:
        case P::BoolToUInt:
        case P::Ballot:
            // HLSL's bool argument: a number converts to it (as in `if`).
            if (!arity(1) || args[0]->kind != TypeKind::Scalar) return nullptr;
            params.assign(1, types.boolType());
            return in.pattern == P::BoolToBool ? types.boolType()
                   : in.pattern == P::BoolToUInt ? types.uintType()
                                                 : types.vector(ScalarKind::UInt, 4);
        case P::ScalarToBool:
            if (!arity(1) || args[0]->kind != TypeKind::Scalar) return nullptr;
            params.assign(1, args[0]);
            return types.boolType();
        case P::ReadLane:
            if (!arity(2) || !numeric(args[0]) || args[0]->kind == TypeKind::Matrix || args[1]->kind != TypeKind::Scalar ||
                !isIntegerScalar(args[1]->scalar))
                return nullptr;
            params = {args[0], types.uintType()};
            return args[0];
        case P::Select: {
            if (!arity(3) || !numeric(args[0]) || !numeric(args[1]) || !numeric(args[2])) return nullptr;
            std::vector<Type*> values{args[1], args[2]};
            Type* shape = nullptr;
            ScalarKind elem;
            if (!unifyShape(values, shape) || !unifyElement(values, E::Any, elem)) return nullptr;
            Type* value = types.withElement(shape, elem);
            // The condition has the values' shape (a scalar condition with vector values selects whole).
            Type* condition = args[0]->kind == TypeKind::Scalar ? types.boolType() : types.withElement(value, ScalarKind::Bool);
            if (args[0]->kind != TypeKind::Scalar && !args[0]->sameShape(value)) return nullptr;
            params = {condition, value, value};
            return value;
        }
        case P::AsDouble: {
            if (!arity(2) || !numeric(args[0]) || args[0]->kind == TypeKind::Matrix || !args[0]->sameShape(args[1])) return nullptr;
            params.assign(2, types.withElement(args[0], ScalarKind::UInt));
            return types.withElement(args[0], ScalarKind::Double);
        }
        case P::Dst:
            if (!arity(2)) return nullptr;
            params.assign(2, types.vector(ScalarKind::Float, 4));
            return types.vector(ScalarKind::Float, 4);
        case P::Lit:
            if (!arity(3)) return nullptr;
            params.assign(3, types.floatType());
            return types.vector(ScalarKind::Float, 4);
        case P::Interlocked:
        case P::Interlocked3: {
            size_t fixed = in.pattern == P::Interlocked ? 2 : 4;
            if (args.size() != fixed && !(in.pattern == P::Interlocked && args.size() == 3)) return nullptr;
            if (args[0]->kind != TypeKind::Scalar || !isIntegerScalar(args[0]->scalar)) return nullptr;
            params.assign(args.size(), args[0]);
            return types.voidType();
        }
        default: break;
    }
    for (Type* a : args)
        if (!numeric(a)) return nullptr;
    ScalarKind elem;
    Type* shape = nullptr;
    auto elementwise = [&](size_t n) -> Type* {
        if (!arity(n) || !unifyShape(args, shape) || !unifyElement(args, in.elements, elem)) return nullptr;
        Type* t = types.withElement(shape, elem);
        params.assign(n, t);
        return t;
    };
    switch (in.pattern) {
        case P::Map1: return elementwise(1);
        case P::Map2: return elementwise(2);
        case P::Map3: return elementwise(3);
        case P::Clip: return elementwise(1) ? types.voidType() : nullptr;
        case P::ToBool1: return elementwise(1) ? types.boolType() : nullptr;
        case P::ToBoolMap1: {
            Type* t = elementwise(1);
            return t ? types.withElement(t, ScalarKind::Bool) : nullptr;
        }
        case P::ToIntMap1: {
            Type* t = elementwise(1);
            return t ? types.withElement(t, ScalarKind::Int) : nullptr;
        }
        case P::Reinterpret: {
            if (!arity(1)) return nullptr;
            params.assign(1, args[0]);
            return types.withElement(args[0], in.reinterpretAs);
        }
        case P::VecToScalar:
        case P::VecToVec: {
            if (!arity(1) || args[0]->kind == TypeKind::Matrix || !unifyElement(args, in.elements, elem)) return nullptr;
            Type* v = types.withElement(args[0], elem);
            params.assign(1, v);
            return in.pattern == P::VecToVec ? v : types.scalar(elem);
        }
        case P::Vec2ToScalar:
        case P::Vec2ToVec:
        case P::Refract: {
            size_t n = in.pattern == P::Refract ? 3 : 2;
            if (!arity(n)) return nullptr;
            std::vector<Type*> vecs(args.begin(), args.begin() + 2);
            if (!unifyShape(vecs, shape) || shape->kind == TypeKind::Matrix || !unifyElement(args, in.elements, elem))
                return nullptr;
            Type* v = types.withElement(shape, elem);
            params.assign(2, v);
            if (n == 3) params.push_back(types.scalar(elem));
            return in.pattern == P::Vec2ToScalar ? types.scalar(elem) : v;
        }
        case P::Cross: {
            if (!arity(2) || !unifyElement(args, in.elements, elem)) return nullptr;
            Type* v = types.vector(elem, 3);
            params.assign(2, v);
            return v;
        }
        case P::Transpose:
            if (!arity(1) || args[0]->kind != TypeKind::Matrix) return nullptr;
            params.assign(1, args[0]);
            return types.matrix(args[0]->scalar, args[0]->cols, args[0]->rows);
        case P::Determinant:
            if (!arity(1) || args[0]->kind != TypeKind::Matrix || args[0]->rows != args[0]->cols) return nullptr;
            if (!unifyElement(args, in.elements, elem)) return nullptr;
            params.assign(1, types.withElement(args[0], elem));
            return types.scalar(elem);
        case P::Mul: {
            if (!arity(2) || !unifyElement(args, in.elements, elem)) return nullptr;
            Type* a = args[0];
            Type* b = args[1];
            params = {types.withElement(a, elem), types.withElement(b, elem)};
            if (a->kind == TypeKind::Scalar) return types.withElement(b, elem);
            if (b->kind == TypeKind::Scalar) return types.withElement(a, elem);
            if (a->kind == TypeKind::Vector && b->kind == TypeKind::Vector)
                return a->cols == b->cols ? types.scalar(elem) : nullptr;
            if (a->kind == TypeKind::Vector)  // row vector times matrix
                return a->cols == b->rows ? types.vector(elem, b->cols) : nullptr;
            if (b->kind == TypeKind::Vector)  // matrix times column vector
                return a->cols == b->cols ? types.vector(elem, a->rows) : nullptr;
            return a->cols == b->rows ? types.matrix(elem, a->rows, b->cols) : nullptr;
        }
        default: return nullptr;
    }
}

namespace {

// Coordinates a texture's Sample takes, and whether it is an array (Load then takes one more component).
uint32_t textureDims(ResourceKind kind) {
    switch (kind) {
        case ResourceKind::Texture1D:
        case ResourceKind::RWTexture1D: return 1;
        case ResourceKind::Texture1DArray:
        case ResourceKind::RWTexture1DArray:
        case ResourceKind::Texture2D:
        case ResourceKind::RWTexture2D: return 2;
        case ResourceKind::Texture2DArray:
        case ResourceKind::RWTexture2DArray:
        case ResourceKind::Texture3D:
        case ResourceKind::RWTexture3D:
        case ResourceKind::TextureCube: return 3;
        case ResourceKind::TextureCubeArray: return 4;
        default: return 0;
    }
}

bool isSampledTexture(ResourceKind kind) { return kind <= ResourceKind::TextureCubeArray; }

Type* coord(TypeContext& types, ScalarKind k, uint32_t n) { return n == 1 ? types.scalar(k) : types.vector(k, n); }

}  // namespace

Type* resolveResourceMethod(TypeContext& types, Type* res, std::string_view m, const std::vector<Type*>& args,
                            std::vector<Type*>& params, bool& known) {
    known = true;
    params.clear();
    if (isCombinedSampler(res->resource)) {
        // A combined texture-sampler has the methods of its texture, the sampling ones without the sampler
        // argument (Slang's Sampler2D.Sample(location)): checked as the texture's with the sampler put back.
        Type* texture = types.resource(combinedTextureKind(res->resource), res->element);
        const bool samples = m.substr(0, 6) == "Sample" || m.substr(0, 6) == "Gather";
        if (!samples) return resolveResourceMethod(types, texture, m, args, params, known);
        std::vector<Type*> withSampler = args;
        const bool cmp = m.substr(0, 9) == "SampleCmp";
        withSampler.insert(withSampler.begin(),
                           types.resource(cmp ? ResourceKind::SamplerComparisonState : ResourceKind::SamplerState, nullptr));
        Type* result = resolveResourceMethod(types, texture, m, withSampler, params, known);
        if (!params.empty()) params.erase(params.begin());
        return result;
    }
    ResourceKind kind = res->resource;
    uint32_t dims = textureDims(kind);
    Type* sampler = types.resource(ResourceKind::SamplerState, nullptr);
    Type* cmpSampler = types.resource(ResourceKind::SamplerComparisonState, nullptr);
    Type* f = types.floatType();
    Type* uv = dims ? coord(types, ScalarKind::Float, dims) : nullptr;
    // Offsets (the optional last argument) have the texture's dimensions without the array layer.
    uint32_t offsetDims = kind == ResourceKind::Texture2DArray || kind == ResourceKind::Texture1DArray ? dims - 1 : dims;
    auto withOffset = [&](std::vector<Type*> fixed) -> bool {
        if (args.size() != fixed.size() && args.size() != fixed.size() + 1) return false;
        if (args.size() == fixed.size() + 1) fixed.push_back(coord(types, ScalarKind::Int, offsetDims));
        params = std::move(fixed);
        return true;
    };
    if (isSampledTexture(kind)) {
        if (m == "Sample") return withOffset({sampler, uv}) ? res->element : nullptr;
        if (m == "SampleBias") return withOffset({sampler, uv, f}) ? res->element : nullptr;
        if (m == "SampleLevel") return withOffset({sampler, uv, f}) ? res->element : nullptr;
        if (m == "SampleGrad") {
            Type* grad = coord(types, ScalarKind::Float, offsetDims);
            return withOffset({sampler, uv, grad, grad}) ? res->element : nullptr;
        }
        if (m == "SampleCmp" || m == "SampleCmpLevelZero") return withOffset({cmpSampler, uv, f}) ? f : nullptr;
        if (m == "Gather") return withOffset({sampler, uv}) ? types.vector(res->element->scalar, 4) : nullptr;
    }
    if (dims && m == "Load") {
        // Sampled textures take the mip level as one more coordinate; RW textures do not.
        uint32_t n = dims + (isSampledTexture(kind) ? 1 : 0);
        if (!withOffset({coord(types, ScalarKind::Int, std::min<uint32_t>(n, 4))})) return nullptr;
        return res->element;
    }
    if (m == "GetDimensions") {
        // Every form takes only uint or float outputs (and an optional leading mip level); the count is
        // checked against the largest form.
        if (args.empty() || args.size() > 5) return nullptr;
        for (Type* a : args) {
            if (a->kind != TypeKind::Scalar || a->scalar == ScalarKind::Bool) return nullptr;
            params.push_back(a);
        }
        return types.voidType();
    }
    bool bytes = kind == ResourceKind::ByteAddressBuffer || kind == ResourceKind::RWByteAddressBuffer;
    if (bytes) {
        for (uint32_t n = 1; n <= 4; ++n) {
            std::string load = n == 1 ? "Load" : "Load" + std::to_string(n);
            std::string store = n == 1 ? "Store" : "Store" + std::to_string(n);
            if (m == load) {
                if (args.size() != 1) return nullptr;
                params = {types.uintType()};
                return coord(types, ScalarKind::UInt, n);
            }
            // Atomics at a byte offset: (offset, value) and (offset, value, out original).
            if (n == 1 && kind == ResourceKind::RWByteAddressBuffer && m.substr(0, 11) == "Interlocked" &&
                m != "InterlockedCompareExchange" && m != "InterlockedCompareStore") {
                if (args.size() != 2 && args.size() != 3) return nullptr;
                params.assign(args.size(), types.uintType());
                return types.voidType();
            }
            if (m == store && kind == ResourceKind::RWByteAddressBuffer) {
                if (args.size() != 2) return nullptr;
                params = {types.uintType(), coord(types, ScalarKind::UInt, n)};
                return types.voidType();
            }
        }
    }
    if ((kind == ResourceKind::Buffer || kind == ResourceKind::RWBuffer) && m == "Load") {
        if (args.size() != 1) return nullptr;  // Load(int location); the status form is not available
        params = {types.scalar(ScalarKind::Int)};
        return res->element;
    }
    if ((kind == ResourceKind::StructuredBuffer || kind == ResourceKind::RWStructuredBuffer) && m == "Load") {
        if (args.size() != 1) return nullptr;
        params = {types.uintType()};
        return res->element;
    }
    known = false;
    return nullptr;
}

Type* resourceIndexResult(TypeContext& types, Type* res, Type*& indexType) {
    switch (combinedTextureKind(res->resource)) {
        case ResourceKind::StructuredBuffer:
        case ResourceKind::RWStructuredBuffer:
        case ResourceKind::Buffer:
        case ResourceKind::RWBuffer:
        case ResourceKind::RWTexture1D:
            indexType = types.uintType();
            return res->element;
        case ResourceKind::RWTexture2D:
        case ResourceKind::Texture2D:
        case ResourceKind::RWTexture1DArray:
        case ResourceKind::Texture1DArray:
            indexType = types.vector(ScalarKind::UInt, 2);
            return res->element;
        case ResourceKind::RWTexture2DArray:
        case ResourceKind::RWTexture3D:
        case ResourceKind::Texture3D:
        case ResourceKind::Texture2DArray:
            indexType = types.vector(ScalarKind::UInt, 3);
            return res->element;
        default: return nullptr;
    }
}

}  // namespace facet::compiler::sema
