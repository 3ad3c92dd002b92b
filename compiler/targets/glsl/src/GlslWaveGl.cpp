// Wave intrinsics on the GL target. Mesa's llvmpipe (OpenGL 4.5) has no GL_KHR_shader_subgroup; it has
// GL_ARB_shader_ballot (lane index and count, a 64-bit ballot, reading another lane's value) and
// GL_ARB_shader_group_vote (all/any). The rest is built from them: a reduction or prefix scan reads each
// active lane's value in turn (readInvocationARB with a lane index every active invocation agrees on, so
// the read is uniform), which gives the same result as the subgroup operation, lane order included.
#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

struct Reduction {
    const char* hlsl;
    const char* combine;  // how r and v combine: an operator, or a function of (r, v)
    bool function;
    bool prefix;          // only the lanes below this one (exclusive scan)
    const char* identity; // the empty reduction ("" when the first lane's value starts it)
};

constexpr Reduction kReductions[] = {
    {"WaveActiveSum", "+", false, false, "0"},     {"WaveActiveProduct", "*", false, false, "1"},
    {"WaveActiveMin", "min", true, false, ""},     {"WaveActiveMax", "max", true, false, ""},
    {"WaveActiveBitAnd", "&", false, false, ""},   {"WaveActiveBitOr", "|", false, false, "0"},
    {"WaveActiveBitXor", "^", false, false, "0"},  {"WavePrefixSum", "+", false, true, "0"},
    {"WavePrefixProduct", "*", false, true, "1"},
};

}  // namespace

std::string GlslWriter::waveIntrinsicGl(const ir::Expr* e) {
    const std::string_view n = e->name;
    const std::vector<ir::Expr*>& ops = e->operands;
    auto arg = [&](size_t i) { return expr(ops[i]); };
    needExtension("GL_ARB_shader_ballot");
    needExtension("GL_ARB_gpu_shader_int64");  // ballotARB's result
    // The active lanes as two 32-bit words, and whether lane i is among them.
    needHelper("wave active",
               "bool facet_laneIn(uvec2 mask, uint i) { return ((mask[i >> 5u] >> (i & 31u)) & 1u) != 0u; }\n");
    if (n == "WaveGetLaneCount") return "gl_SubGroupSizeARB";
    if (n == "WaveGetLaneIndex") return "gl_SubGroupInvocationARB";
    if (n == "WaveActiveBallot") return "uvec4(unpackUint2x32(ballotARB(" + arg(0) + ")), 0u, 0u)";
    if (n == "WaveActiveCountBits" || n == "WavePrefixCountBits") {
        needHelper("wave count",
                   "uint facet_countBits(uvec2 m) { return uint(bitCount(m.x) + bitCount(m.y)); }\n");
        std::string mask = "unpackUint2x32(ballotARB(" + arg(0) + "))";
        if (n == "WavePrefixCountBits") mask = "(" + mask + " & unpackUint2x32(gl_SubGroupLtMaskARB))";
        return "facet_countBits(" + mask + ")";
    }
    if (n == "WaveIsFirstLane") {
        needHelper("wave first",
                   "bool facet_isFirstLane() { uvec2 m = unpackUint2x32(ballotARB(true));\n"
                   "    uint first = m.x != 0u ? uint(findLSB(m.x)) : 32u + uint(findLSB(m.y));\n"
                   "    return gl_SubGroupInvocationARB == first; }\n");
        return "facet_isFirstLane()";
    }
    if (n == "WaveActiveAllTrue" || n == "WaveActiveAnyTrue") {
        needExtension("GL_ARB_shader_group_vote");
        return std::string(n == "WaveActiveAllTrue" ? "allInvocationsARB(" : "anyInvocationARB(") + arg(0) + ")";
    }
    const ir::Type* t = ops.empty() ? nullptr : ops[0]->type;
    // readFirstInvocationARB / readInvocationARB take float, int and uint scalars and vectors.
    const bool readable = t && (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector) &&
                          (t->scalar == ScalarKind::Float || t->scalar == ScalarKind::Int || t->scalar == ScalarKind::UInt);
    if (n == "WaveActiveAllEqual") {
        if (!readable) return unsupported(e->loc, "WaveActiveAllEqual of " + ast::typeName(t) + " on the GL target");
        needExtension("GL_ARB_shader_group_vote");
        const std::string v = arg(0);
        return "allInvocationsARB(" + v + " == readFirstInvocationARB(" + v + "))";
    }
    if (!readable) return unsupported(e->loc, std::string(n) + " of " + (t ? ast::typeName(t) : "?") + " on the GL target");
    if (n == "WaveReadLaneFirst") return "readFirstInvocationARB(" + arg(0) + ")";
    if (n == "WaveReadLaneAt") {
        // readInvocationARB needs a lane index all lanes agree on; HLSL's may differ per lane: every active lane
        // is read in turn (a uniform index) and each keeps the one it asked for.
        const std::string type = typeName(t, e->loc);
        const std::string fn = "facet_readLaneAt_" + type;
        needHelper(fn, type + " " + fn + "(" + type + " v, uint lane) {\n"
                   "    uvec2 lanes = unpackUint2x32(ballotARB(true));\n"
                   "    " + type + " r = v;\n"
                   "    for (uint i = 0u; i < gl_SubGroupSizeARB; ++i) {\n"
                   "        if (!facet_laneIn(lanes, i)) continue;\n"
                   "        " + type + " w = readInvocationARB(v, i);\n"
                   "        if (i == lane) r = w;\n"
                   "    }\n    return r;\n}\n");
        return fn + "(" + arg(0) + ", " + arg(1) + ")";
    }
    for (const Reduction& r : kReductions) {
        if (n != r.hlsl) continue;
        const std::string type = typeName(t, e->loc);
        const std::string fn = std::string("facet_") + r.hlsl + "_" + type;
        const std::string start = *r.identity ? type + "(" + r.identity + ")" : "readFirstInvocationARB(v)";
        const std::string step = r.function ? std::string("r = ") + r.combine + "(r, w)" : std::string("r = r ") + r.combine + " w";
        std::string body = type + " " + fn + "(" + type + " v) {\n" +
                           "    uvec2 lanes = unpackUint2x32(ballotARB(true));\n" +
                           "    " + type + " r = " + start + ";\n" +
                           "    for (uint i = 0u; i < gl_SubGroupSizeARB; ++i) {\n" +
                           "        if (!facet_laneIn(lanes, i)) continue;\n" +
                           "        " + type + " w = readInvocationARB(v, i);\n";
        // Every lane runs every iteration (the read must be uniform); a scan keeps the lanes below its own.
        if (r.prefix) body += "        if (i < gl_SubGroupInvocationARB) " + step + ";\n";
        else body += "        " + step + ";\n";
        body += "    }\n    return r;\n}\n";
        needHelper(fn, body);
        return fn + "(" + arg(0) + ")";
    }
    return unsupported(e->loc, "the wave intrinsic " + std::string(n) + " on the GL target");
}

}  // namespace facet::compiler::targets
