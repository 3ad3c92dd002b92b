// The HLSL intrinsics GLSL has no one function for: those with `out` results (sincos, modf, frexp, the
// three-argument asuint), and msad4, D3DCOLORtoUBYTE4, and/or, dot4add_*, noise. Each is a helper function per type
// where GLSL needs one, so every argument is evaluated once.
#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

bool isStorageImageElement(const ir::Expr* e) {
    return e->op == ExprOp::Index && e->operands[0]->type->kind == TypeKind::Resource &&
           e->operands[0]->type->resource >= ast::ResourceKind::RWTexture1D &&
           e->operands[0]->type->resource <= ast::ResourceKind::RWTexture3D;
}

}  // namespace

std::string GlslWriter::outArgument(const ir::Expr* e) {
    if (isStorageImageElement(e)) return unsupported(e->loc, "a storage image element as an intrinsic's out argument");
    if (writesTransposedField(e)) return unsupported(e->loc, "(part of) a column_major matrix as an intrinsic's out argument");
    return expr(e);
}

std::string GlslWriter::libraryIntrinsic(const ir::Expr* e) {
    const std::string_view n = e->name;
    const std::vector<ir::Expr*>& ops = e->operands;
    if (ops.empty()) return {};
    const ir::Type* t0 = ops[0]->type;
    if (n == "sincos") {
        const std::string t = typeName(t0, e->loc);
        needHelper("sincos " + t, "void facet_sincos(" + t + " x, out " + t + " s, out " + t +
                                      " c) { s = sin(x); c = cos(x); }\n");
        return "facet_sincos(" + expr(ops[0]) + ", " + outArgument(ops[1]) + ", " + outArgument(ops[2]) + ")";
    }
    if (n == "modf") return "modf(" + expr(ops[0]) + ", " + outArgument(ops[1]) + ")";  // the same split in GLSL
    if (n == "frexp") {
        // GLSL's exponent is an int; HLSL's (and Slang's) has the value's float type.
        const std::string t = typeName(t0, e->loc);
        const std::string i = t0->kind == TypeKind::Vector ? vectorTypeName(ScalarKind::Int, t0->cols, e->loc) : "int";
        needHelper("frexp " + t, t + " facet_frexp(" + t + " x, out " + t + " e) { " + i + " p; " + t +
                                     " m = frexp(x, p); e = " + t + "(p); return m; }\n");
        return "facet_frexp(" + expr(ops[0]) + ", " + outArgument(ops[1]) + ")";
    }
    if (n == "asuint" && ops.size() == 3) {
        // asuint(double, out low, out high): the two words of each double.
        const std::string d = typeName(t0, e->loc), u = typeName(ops[1]->type, e->loc);
        std::string body = "void facet_split_double(" + d + " v, out " + u + " lo, out " + u + " hi) { ";
        const uint32_t width = t0->kind == TypeKind::Vector ? t0->cols : 1;
        for (uint32_t c = 0; c < width; ++c) {
            const std::string at = width == 1 ? "" : "[" + std::to_string(c) + "]";
            body += "uvec2 w" + std::to_string(c) + " = unpackDouble2x32(v" + at + "); lo" + at + " = w" +
                    std::to_string(c) + ".x; hi" + at + " = w" + std::to_string(c) + ".y; ";
        }
        needHelper("split double " + d, body + "}\n");
        return "facet_split_double(" + expr(ops[0]) + ", " + outArgument(ops[1]) + ", " + outArgument(ops[2]) + ")";
    }
    if (n == "msad4") {
        // D3D's masked sum of absolute differences: the reference's four bytes against the source's bytes
        // at each of four byte alignments; a zero reference byte counts nothing.
        needHelper("msad4",
                   "uvec4 facet_msad4(uint ref, uvec2 src, uvec4 acc) {\n"
                   "    for (int i = 0; i < 4; ++i) {\n"
                   "        uint window = i == 0 ? src.x : ((src.x >> uint(8 * i)) | (src.y << uint(32 - 8 * i)));\n"
                   "        for (int j = 0; j < 4; ++j) {\n"
                   "            int r = int((ref >> uint(8 * j)) & 0xffu);\n"
                   "            int s = int((window >> uint(8 * j)) & 0xffu);\n"
                   "            if (r != 0) acc[i] += uint(abs(r - s));\n"
                   "        }\n"
                   "    }\n"
                   "    return acc;\n"
                   "}\n");
        return "facet_msad4(" + expr(ops[0]) + ", " + expr(ops[1]) + ", " + expr(ops[2]) + ")";
    }
    if (n == "noise") {
        // Slang's core module: the deprecated noise() is 0 outside D3D9's texture shaders (its argument still
        // evaluated, through a helper).
        const std::string t = typeName(t0, e->loc);
        needHelper("noise " + t, "float facet_noise(" + t + " x) { return 0.0; }\n");
        return "facet_noise(" + expr(ops[0]) + ")";
    }
    if (n == "D3DCOLORtoUBYTE4") return "ivec4(" + operand(ops[0]) + ".zyxw * 255.001999)";  // Slang's scale
    if (n == "and" || n == "or") {
        const char* op = n == "and" ? " && " : " || ";
        if (t0->kind == TypeKind::Scalar) return "(" + operand(ops[0]) + op + operand(ops[1]) + ")";
        // Elementwise: GLSL's && takes scalars only.
        const std::string t = typeName(t0, e->loc);
        std::string body = t + " facet_" + std::string(n) + "(" + t + " a, " + t + " b) { return " + t + "(";
        for (uint32_t c = 0; c < t0->cols; ++c)
            body += std::string(c ? ", " : "") + "a[" + std::to_string(c) + "]" + op + "b[" + std::to_string(c) + "]";
        needHelper(std::string(n) + " " + t, body + "); }\n");
        return "facet_" + std::string(n) + "(" + expr(ops[0]) + ", " + expr(ops[1]) + ")";
    }
    if (n == "dot4add_u8packed" || n == "dot4add_i8packed") {
        // The four byte products of a and b (unsigned or signed bytes) added to the accumulator.
        const bool s = n == "dot4add_i8packed";
        const std::string t = s ? "int" : "uint";
        needHelper(std::string(n),
                   t + " facet_" + std::string(n) + "(uint a, uint b, " + t + " acc) {\n"
                   "    for (int i = 0; i < 4; ++i) acc += " +
                       (s ? "bitfieldExtract(int(a), 8 * i, 8) * bitfieldExtract(int(b), 8 * i, 8)"
                          : "bitfieldExtract(a, 8 * i, 8) * bitfieldExtract(b, 8 * i, 8)") +
                       ";\n"
                       "    return acc;\n"
                       "}\n");
        return "facet_" + std::string(n) + "(" + expr(ops[0]) + ", " + expr(ops[1]) + ", " + expr(ops[2]) + ")";
    }
    return {};
}

}  // namespace facet::compiler::targets
