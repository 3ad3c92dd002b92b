// HLSL intrinsics in GLSL. Operands already have the types the intrinsic's signature gives them (lowering
// made the conversions explicit), so most are a rename; the rest are spelled out here.
#include <algorithm>

#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

struct Rename {
    const char* hlsl;
    const char* glsl;
};

constexpr Rename kRenames[] = {
    {"abs", "abs"},
    {"sin", "sin"},
    {"cos", "cos"},
    {"tan", "tan"},
    {"asin", "asin"},
    {"acos", "acos"},
    {"atan", "atan"},
    {"sinh", "sinh"},
    {"cosh", "cosh"},
    {"tanh", "tanh"},
    {"exp", "exp"},
    {"exp2", "exp2"},
    {"log", "log"},
    {"log2", "log2"},
    {"sqrt", "sqrt"},
    {"floor", "floor"},
    {"ceil", "ceil"},
    {"round", "round"},
    {"trunc", "trunc"},
    {"radians", "radians"},
    {"degrees", "degrees"},
    {"pow", "pow"},
    {"step", "step"},
    {"min", "min"},
    {"max", "max"},
    {"smoothstep", "smoothstep"},
    {"clamp", "clamp"},
    {"length", "length"},
    {"dot", "dot"},
    {"distance", "distance"},
    {"normalize", "normalize"},
    {"faceforward", "faceforward"},
    {"reflect", "reflect"},
    {"refract", "refract"},
    {"cross", "cross"},
    {"transpose", "transpose"},
    {"determinant", "determinant"},
    {"fma", "fma"},
    {"isnan", "isnan"},
    {"isinf", "isinf"},
    {"fwidth", "fwidth"},
    {"rsqrt", "inversesqrt"},
    {"frac", "fract"},
    {"lerp", "mix"},
    {"ddx", "dFdx"},
    {"ddy", "dFdy"},
    {"ddx_fine", "dFdxFine"},
    {"ddy_fine", "dFdyFine"},
    {"ddx_coarse", "dFdxCoarse"},
    {"ddy_coarse", "dFdyCoarse"},
    {"atan2", "atan"},
    {"reversebits", "bitfieldReverse"},
    {"InterlockedAdd", "atomicAdd"},
    {"InterlockedMin", "atomicMin"},
    {"InterlockedMax", "atomicMax"},
    {"InterlockedAnd", "atomicAnd"},
    {"InterlockedOr", "atomicOr"},
    {"InterlockedXor", "atomicXor"},
    {"InterlockedExchange", "atomicExchange"},
};

const char* renamed(std::string_view name) {
    for (const Rename& r : kRenames)
        if (name == r.hlsl) return r.glsl;
    return nullptr;
}

uint32_t width(const ir::Type* t) { return t->kind == TypeKind::Vector ? t->cols : 1; }

}  // namespace

std::string GlslWriter::rangeLimit(const ir::Type* t, bool max, SourceLoc at) {
    // IRangedValue's limits, as Slang's core module has them (a float's minValue is the most negative one).
    if (t->kind != TypeKind::Scalar) return unsupported(at, "maxValue/minValue of " + ast::typeName(t));
    switch (t->scalar) {
        case ScalarKind::Int: return max ? "2147483647" : "(-2147483647 - 1)";
        case ScalarKind::UInt: return max ? "4294967295u" : "0u";
        case ScalarKind::Int64:
            return scalarTypeName(t->scalar, at), max ? "9223372036854775807l" : "(-9223372036854775807l - 1l)";
        case ScalarKind::UInt64: return scalarTypeName(t->scalar, at), max ? "18446744073709551615ul" : "0ul";
        case ScalarKind::Half:
            return scalarTypeName(t->scalar, at) + (max ? "(65504.0)" : "(-65504.0)");
        case ScalarKind::Float: return max ? "uintBitsToFloat(0x7f7fffffu)" : "uintBitsToFloat(0xff7fffffu)";
        case ScalarKind::Double: return max ? "1.7976931348623157e308lf" : "-1.7976931348623157e308lf";
        default: return unsupported(at, "maxValue/minValue of " + ast::typeName(t));
    }
}

std::string GlslWriter::waveIntrinsic(const ir::Expr* e) {
    const std::string_view n = e->name;
    const std::vector<ir::Expr*>& ops = e->operands;
    auto arg = [&](size_t i) { return expr(ops[i]); };
    struct Wave {
        const char* hlsl;
        const char* glsl;
        const char* extension;  // GL_KHR_shader_subgroup_<this>
    };
    static constexpr Wave kWave[] = {
        {"WaveIsFirstLane", "subgroupElect", "basic"},
        {"WaveActiveSum", "subgroupAdd", "arithmetic"},
        {"WaveActiveProduct", "subgroupMul", "arithmetic"},
        {"WaveActiveMin", "subgroupMin", "arithmetic"},
        {"WaveActiveMax", "subgroupMax", "arithmetic"},
        {"WaveActiveBitAnd", "subgroupAnd", "arithmetic"},
        {"WaveActiveBitOr", "subgroupOr", "arithmetic"},
        {"WaveActiveBitXor", "subgroupXor", "arithmetic"},
        {"WavePrefixSum", "subgroupExclusiveAdd", "arithmetic"},
        {"WavePrefixProduct", "subgroupExclusiveMul", "arithmetic"},
        {"WaveActiveAllTrue", "subgroupAll", "vote"},
        {"WaveActiveAnyTrue", "subgroupAny", "vote"},
        {"WaveActiveAllEqual", "subgroupAllEqual", "vote"},
        {"WaveActiveBallot", "subgroupBallot", "ballot"},
        {"WaveReadLaneFirst", "subgroupBroadcastFirst", "ballot"},
        {"WaveReadLaneAt", "subgroupShuffle", "shuffle"},
        {"QuadReadAcrossX", "subgroupQuadSwapHorizontal", "quad"},
        {"QuadReadAcrossY", "subgroupQuadSwapVertical", "quad"},
        {"QuadReadAcrossDiagonal", "subgroupQuadSwapDiagonal", "quad"},
        {"QuadReadLaneAt", "subgroupQuadBroadcast", "quad"},
    };
    if (!vulkan()) return waveIntrinsicGl(e);
    needExtension("GL_KHR_shader_subgroup_basic");
    if (n == "WaveGetLaneCount") return "gl_SubgroupSize";
    if (n == "WaveGetLaneIndex") return "gl_SubgroupInvocationID";
    if (n == "WaveActiveCountBits" || n == "WavePrefixCountBits") {
        needExtension("GL_KHR_shader_subgroup_ballot");
        return std::string(n == "WaveActiveCountBits" ? "subgroupBallotBitCount" : "subgroupBallotExclusiveBitCount") +
               "(subgroupBallot(" + arg(0) + "))";
    }
    for (const Wave& w : kWave) {
        if (n != w.hlsl) continue;
        needExtension(std::string("GL_KHR_shader_subgroup_") + w.extension);
        if (ops.empty()) return std::string(w.glsl) + "()";
        // HLSL's bool results of integer-typed ops stay as GLSL gives them; a bool operand to a sum is not
        // accepted by sema, so every operand here is as GLSL's overloads take it.
        std::string call = std::string(w.glsl) + "(" + arg(0);
        if (ops.size() == 2) call += ", " + arg(1);
        return call + ")";
    }
    return unsupported(e->loc, "the wave intrinsic " + std::string(n));
}

std::string GlslWriter::statementIntrinsic(const ir::Expr* e) {
    if (!e || e->op != ExprOp::Intrinsic) return {};
    const std::string_view n = e->name;
    if (n == "GroupMemoryBarrier") return "memoryBarrierShared()";
    if (n == "GroupMemoryBarrierWithGroupSync") return "memoryBarrierShared(); barrier()";
    if (n == "DeviceMemoryBarrier") return "memoryBarrierBuffer(); memoryBarrierImage()";
    if (n == "DeviceMemoryBarrierWithGroupSync") return "memoryBarrierBuffer(); memoryBarrierImage(); barrier()";
    if (n == "AllMemoryBarrier") return "memoryBarrier()";
    if (n == "AllMemoryBarrierWithGroupSync") return "memoryBarrier(); barrier()";
    if (n == "clip") {
        const ir::Type* t = e->operands[0]->type;
        if (t->kind == TypeKind::Vector)
            return "if (any(lessThan(" + expr(e->operands[0]) + ", " + zeroOf(t, e->loc) + "))) discard";
        return "if (" + operand(e->operands[0]) + " < " + zeroOf(t, e->loc) + ") discard";
    }
    return {};
}

std::string GlslWriter::intrinsic(const ir::Expr* e) {
    const std::string_view n = e->name;
    const std::vector<ir::Expr*>& ops = e->operands;
    auto arg = [&](size_t i) { return expr(ops[i]); };
    auto args = [&](size_t count) {
        std::string out;
        for (size_t i = 0; i < count && i < ops.size(); ++i) out += (i ? ", " : "") + expr(ops[i]);
        return out;
    };
    const ir::Type* t0 = ops.empty() ? nullptr : ops[0]->type;

    std::string statements = statementIntrinsic(e);
    if (!statements.empty()) return statements;
    if (n == "__maxValue" || n == "__minValue") return rangeLimit(e->type, n == "__maxValue", e->loc);
    if (n.rfind("Wave", 0) == 0 || n.rfind("Quad", 0) == 0) return waveIntrinsic(e);
    if (n == "detach" || n == "NonUniformResourceIndex") return arg(0);
    if (n == "select") {
        if (ops[0]->type->kind == TypeKind::Scalar)
            return "(" + operand(ops[0]) + " ? " + operand(ops[1]) + " : " + operand(ops[2]) + ")";
        return "mix(" + arg(2) + ", " + arg(1) + ", " + arg(0) + ")";
    }
    if (n == "asdouble") {
        if (t0->kind == TypeKind::Scalar) return "packDouble2x32(uvec2(" + args(2) + "))";
        std::string out = typeName(e->type, e->loc) + "(";
        for (uint32_t i = 0; i < width(t0); ++i) {
            const std::string c = "[" + std::to_string(i) + "]";
            out += (i ? ", " : "") + std::string("packDouble2x32(uvec2(") + operand(ops[0]) + c + ", " + operand(ops[1]) + c + "))";
        }
        return out + ")";
    }
    if (n == "dst") {
        // HLSL dst: (1, a.y * b.y, a.z, b.w).
        needHelper("dst", "vec4 facet_dst(vec4 a, vec4 b) { return vec4(1.0, a.y * b.y, a.z, b.w); }\n");
        return "facet_dst(" + args(2) + ")";
    }
    if (n == "lit") {
        // HLSL lit: (1, max(n.l, 0), n.l < 0 || n.h < 0 ? 0 : pow(n.h, m), 1).
        needHelper("lit", "vec4 facet_lit(float l, float h, float m) { return vec4(1.0, max(l, 0.0), "
                          "(l < 0.0 || h < 0.0) ? 0.0 : pow(h, m), 1.0); }\n");
        return "facet_lit(" + args(3) + ")";
    }

    if (n.rfind("Interlocked", 0) == 0) {
        if (ops[0]->op == ExprOp::Index && ops[0]->operands[0]->type->kind == TypeKind::Resource &&
            ops[0]->operands[0]->type->resource >= ast::ResourceKind::RWTexture1D &&
            ops[0]->operands[0]->type->resource <= ast::ResourceKind::RWTexture3D)
            return unsupported(e->loc, "atomics on storage image elements");
        if (ops[0]->type->kind == TypeKind::Scalar &&
            (ops[0]->type->scalar == ScalarKind::Int64 || ops[0]->type->scalar == ScalarKind::UInt64)) {
            // 64-bit buffer atomics: Vulkan's GL_EXT_shader_atomic_int64 (shaderBufferInt64Atomics); GL has
            // only vendor extensions (GL_NV_shader_atomic_int64), which this target does not rely on.
            if (!vulkan()) return unsupported(e->loc, "64-bit atomics (" + std::string(n) + ") on the OpenGL target");
            needExtension("GL_EXT_shader_atomic_int64");
        }
        if (n == "InterlockedCompareExchange") return arg(3) + " = atomicCompSwap(" + args(3) + ")";
        if (n == "InterlockedCompareStore") return "atomicCompSwap(" + args(3) + ")";
        const char* f = renamed(n);
        if (!f) return unsupported(e->loc, "the intrinsic " + std::string(n));
        std::string call = std::string(f) + "(" + args(2) + ")";
        return ops.size() == 3 ? arg(2) + " = " + call : call;
    }
    if (n == "abs" && t0->scalar == ScalarKind::UInt) return arg(0);
    if (n == "dot" && !ast::isFloatScalar(t0->scalar)) {
        // GLSL's dot is for floats only: integer vectors get a helper per type.
        const std::string v = typeName(t0, e->loc), s = typeName(e->type, e->loc);
        std::string sum;
        for (uint32_t i = 0; i < width(t0); ++i)
            sum += std::string(i ? " + " : "") + "a[" + std::to_string(i) + "] * b[" + std::to_string(i) + "]";
        needHelper("dot " + v, s + " facet_dot(" + v + " a, " + v + " b) { return " + sum + "; }\n");
        return "facet_dot(" + args(2) + ")";
    }
    if (n == "sign") return convert("sign(" + arg(0) + ")", t0, e->type, e->loc);
    if (const char* f = renamed(n)) {
        // GLSL's angle, exponential and hyperbolic functions take 32-bit floats only (and half on Vulkan).
        static constexpr std::string_view kFloatOnly[] = {"sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh",
                                                          "tanh", "exp", "exp2", "log", "log2", "pow", "atan2",
                                                          "radians", "degrees"};
        if (t0 && t0->scalar == ScalarKind::Double &&
            std::find(std::begin(kFloatOnly), std::end(kFloatOnly), n) != std::end(kFloatOnly))
            return unsupported(e->loc, std::string(n) + " of double (GLSL has it for float only)");
        return std::string(f) + "(" + args(ops.size()) + ")";
    }

    if (n == "saturate") {
        const char* one = t0->scalar == ScalarKind::Double ? "1.0lf" : "1.0";
        const char* zero = t0->scalar == ScalarKind::Double ? "0.0lf" : "0.0";
        return "clamp(" + arg(0) + ", " + zero + ", " + one + ")";
    }
    if (n == "rcp")
        return "(" + std::string(t0->scalar == ScalarKind::Double ? "1.0lf" : "1.0") + " / " + operand(ops[0]) + ")";
    if (n == "log10" && t0->scalar == ScalarKind::Double) return unsupported(e->loc, "log10 of double (GLSL has log for float only)");
    if (n == "log10") return "(log(" + arg(0) + ") * 0.4342944819)";
    if (n == "fmod") {
        const std::string t = typeName(t0, e->loc);
        needHelper("fmod " + t, t + " facet_fmod(" + t + " x, " + t + " y) { return x - y * trunc(x / y); }\n");
        return "facet_fmod(" + args(2) + ")";
    }
    if (n == "ldexp") return "(" + operand(ops[0]) + " * exp2(" + arg(1) + "))";
    if (n == "mad") return "(" + operand(ops[0]) + " * " + operand(ops[1]) + " + " + operand(ops[2]) + ")";
    if (n == "any" || n == "all") {
        if (t0->kind == TypeKind::Scalar)
            return t0->scalar == ScalarKind::Bool ? arg(0) : "(" + operand(ops[0]) + " != " + zeroOf(t0, e->loc) + ")";
        if (t0->scalar == ScalarKind::Bool) return std::string(n) + "(" + arg(0) + ")";
        return std::string(n) + "(notEqual(" + arg(0) + ", " + zeroOf(t0, e->loc) + "))";
    }
    if (n == "isfinite") {
        if (t0->kind == TypeKind::Scalar) return "!(isnan(" + arg(0) + ") || isinf(" + arg(0) + "))";
        const std::string u = vectorTypeName(ScalarKind::UInt, width(t0), e->loc);
        return "not(" + typeName(e->type, e->loc) + "(" + u + "(isnan(" + arg(0) + ")) | " + u + "(isinf(" + arg(0) +
               "))))";
    }
    if (n == "asfloat" || n == "asint" || n == "asuint") {
        const ScalarKind from = t0->scalar, to = e->type->scalar;
        if (from == to) return arg(0);
        if (from == ScalarKind::Float)
            return std::string(to == ScalarKind::UInt ? "floatBitsToUint(" : "floatBitsToInt(") + arg(0) + ")";
        if (to == ScalarKind::Float)
            return std::string(from == ScalarKind::UInt ? "uintBitsToFloat(" : "intBitsToFloat(") + arg(0) + ")";
        if ((from == ScalarKind::Int || from == ScalarKind::UInt) && (to == ScalarKind::Int || to == ScalarKind::UInt))
            return typeName(e->type, e->loc) + "(" + arg(0) + ")";  // int <-> uint keeps the bits
        return unsupported(e->loc, std::string(n) + " of " + ast::typeName(t0));
    }
    if (n == "f32tof16" || n == "f16tof32") {
        // Scalars directly; vectors through a helper per width, one component at a time.
        const bool pack = n == "f32tof16";
        auto one = [&](const std::string& x) {
            return pack ? "packHalf2x16(vec2(" + x + ", 0.0))" : "unpackHalf2x16(uint(" + x + ")).x";
        };
        if (t0->kind == TypeKind::Scalar) return one(arg(0));
        if (t0->kind != TypeKind::Vector) return unsupported(e->loc, std::string(n) + " of " + ast::typeName(t0));
        const std::string from = typeName(t0, e->loc), to = typeName(e->type, e->loc);
        const std::string fn = std::string("facet_") + std::string(n) + "_" + from;
        std::string body = to + " " + fn + "(" + from + " v) { return " + to + "(";
        for (uint32_t i = 0; i < width(t0); ++i) body += std::string(i ? ", " : "") + one("v[" + std::to_string(i) + "]");
        needHelper(fn, body + "); }\n");
        return fn + "(" + arg(0) + ")";
    }
    if (n == "countbits" || n == "firstbithigh" || n == "firstbitlow") {
        const char* f = n == "countbits" ? "bitCount" : n == "firstbithigh" ? "findMSB" : "findLSB";
        // GLSL returns int-shaped results; HLSL the argument's type.
        const std::string call = std::string(f) + "(" + arg(0) + ")";
        if (e->type->scalar == ScalarKind::Int) return call;
        return typeName(e->type, e->loc) + "(" + call + ")";
    }
    if (n == "mul") {
        const ir::Type* a = ops[0]->type;
        const ir::Type* b = ops[1]->type;
        if (isArrayMatrix(a) || isArrayMatrix(b)) return arrayMatrixMul(e);
        // HLSL rows are GLSL columns (docs/layout.md): every product turns around.
        if (a->kind == TypeKind::Scalar || b->kind == TypeKind::Scalar)
            return "(" + operand(ops[0]) + " * " + operand(ops[1]) + ")";
        if (a->kind == TypeKind::Vector && b->kind == TypeKind::Vector) return "dot(" + args(2) + ")";
        return "(" + operand(ops[1]) + " * " + operand(ops[0]) + ")";
    }
    return unsupported(e->loc, "the intrinsic " + std::string(n));
}

}  // namespace facet::compiler::targets
