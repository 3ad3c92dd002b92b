// Integer and bool matrices. GLSL has float and double matrices only, so HLSL `int2x2` is `ivec2[2]`: the
// array of its rows, which is also the layout's row-major memory (rows `matrixStride` apart in std140 and
// std430 alike), so such matrices in buffers keep their offsets. Operators and mul() go through helpers.
#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

const char* helperSuffix(ast::BinaryOp op) {
    switch (op) {
        case ast::BinaryOp::Add:
            return "add";
        case ast::BinaryOp::Sub:
            return "sub";
        case ast::BinaryOp::Mul:
            return "mul";
        case ast::BinaryOp::Div:
            return "div";
        case ast::BinaryOp::BitAnd:
            return "and";
        case ast::BinaryOp::BitOr:
            return "or";
        case ast::BinaryOp::BitXor:
            return "xor";
        case ast::BinaryOp::Shl:
            return "shl";
        case ast::BinaryOp::Shr:
            return "shr";
        default:
            return nullptr;
    }
}

}  // namespace

std::string GlslWriter::arrayMatrixConstruct(const ir::Expr* e) {
    const ir::Type* t = e->type;
    const std::string row = vectorTypeName(t->scalar, t->cols, e->loc);
    std::string out = typeName(t, e->loc) + "(";
    bool allScalars = true, allRows = e->operands.size() == t->rows;
    for (const ir::Expr* o : e->operands) {
        allScalars = allScalars && o->type->kind == TypeKind::Scalar;
        allRows = allRows && o->type->kind == TypeKind::Vector && o->type->cols == t->cols;
    }
    if (allRows) {
        for (size_t i = 0; i < e->operands.size(); ++i) out += (i ? ", " : "") + expr(e->operands[i]);
        return out + ")";
    }
    if (!allScalars || e->operands.size() != size_t(t->rows) * t->cols)
        return unsupported(e->loc, "this construction of an integer matrix from mixed vectors and scalars");
    for (uint32_t r = 0; r < t->rows; ++r) {
        out += (r ? ", " : "") + row + "(";
        for (uint32_t c = 0; c < t->cols; ++c) out += (c ? ", " : "") + expr(e->operands[r * t->cols + c]);
        out += ")";
    }
    return out + ")";
}

std::string GlslWriter::arrayMatrixBinary(ast::BinaryOp op, const std::string& a, const std::string& b,
                                          const ir::Type* type, SourceLoc at) {
    const char* suffix = helperSuffix(op);
    if (!suffix)
        return unsupported(at, "the operator " + std::string(ast::binaryOpSpelling(op)) + " on integer matrices");
    const std::string t = typeName(type, at), rows = std::to_string(type->rows);
    const std::string name = "facet_matrix_" + std::string(suffix);
    needHelper(name + " " + t, t + " " + name + "(" + t + " a, " + t + " b) {\n    " + t +
                                   " r;\n    for (int i = 0; i < " + rows + "; ++i) r[i] = a[i] " +
                                   std::string(ast::binaryOpSpelling(op)) + " b[i];\n    return r;\n}\n");
    return name + "(" + a + ", " + b + ")";
}

std::string GlslWriter::arrayMatrixMul(const ir::Expr* e) {
    const ir::Type* a = e->operands[0]->type;
    const ir::Type* b = e->operands[1]->type;
    const std::string x = expr(e->operands[0]), y = expr(e->operands[1]);
    if (a->kind == TypeKind::Scalar || b->kind == TypeKind::Scalar) {
        const ir::Type* m = a->kind == TypeKind::Matrix ? a : b;
        const std::string s = a->kind == TypeKind::Scalar ? x : y, mat = a->kind == TypeKind::Scalar ? y : x;
        std::string splatted = typeName(m, e->loc) + "(";
        for (uint32_t r = 0; r < m->rows; ++r)
            splatted += (r ? ", " : "") + vectorTypeName(m->scalar, m->cols, e->loc) + "(" + s + ")";
        return arrayMatrixBinary(ast::BinaryOp::Mul, mat, splatted + ")", m, e->loc);
    }
    const std::string result = typeName(e->type, e->loc);
    if (a->kind == TypeKind::Matrix && b->kind == TypeKind::Vector) {
        // mul(m, v): row r of the result is the dot product of row r with v.
        const std::string m = typeName(a, e->loc), v = typeName(b, e->loc), name = "facet_matrix_times_vector";
        std::string sum;
        for (uint32_t c = 0; c < a->cols; ++c)
            sum += std::string(c ? " + " : "") + "m[r][" + std::to_string(c) + "] * v[" + std::to_string(c) + "]";
        needHelper(name + " " + m, result + " " + name + "(" + m + " m, " + v + " v) {\n    " + result +
                                       " o;\n    for (int r = 0; r < " + std::to_string(a->rows) +
                                       "; ++r) o[r] = " + sum + ";\n    return o;\n}\n");
        return name + "(" + x + ", " + y + ")";
    }
    if (a->kind == TypeKind::Vector && b->kind == TypeKind::Matrix) {
        // mul(v, m): the sum of the rows, each scaled by its component of v.
        const std::string m = typeName(b, e->loc), v = typeName(a, e->loc), name = "facet_vector_times_matrix";
        needHelper(name + " " + m, result + " " + name + "(" + v + " v, " + m + " m) {\n    " + result +
                                       " o = " + result + "(0);\n    for (int r = 0; r < " + std::to_string(b->rows) +
                                       "; ++r) o += m[r] * v[r];\n    return o;\n}\n");
        return name + "(" + x + ", " + y + ")";
    }
    return unsupported(e->loc, "mul of two integer matrices");
}

}  // namespace facet::compiler::targets
