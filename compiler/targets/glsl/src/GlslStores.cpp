// Stores GLSL has no plain l-value for: column_major matrices kept transposed in structs (and arrays of them),
// and compound assignments to storage image elements (imageStore of an imageLoad).
#include <functional>

#include "GlslWriter.h"

namespace facet::compiler::targets {

bool GlslWriter::isTransposedArrayField(const ir::Expr* e) const {
    if (e->op != ExprOp::Field || e->type->kind != TypeKind::Array || !e->type->element ||
        e->type->element->kind != TypeKind::Matrix || isArrayMatrix(e->type->element))
        return false;
    const ir::StructDef* def = passes::structOf(m_module, e->operands[0]->type);
    return def && e->index < def->fields.size() && def->fields[e->index].columnMajor;
}

std::string GlslWriter::transposedStorage(const ir::Expr* m) {
    auto raw = [&](const ir::Expr* field) {
        return operand(field->operands[0]) + "." + fieldName(field->operands[0]->type, field->index, field->loc);
    };
    if (isTransposedField(m)) return raw(m);
    if (m->op == ExprOp::Index && isTransposedArrayField(m->operands[0]))
        return raw(m->operands[0]) + "[" + expr(m->operands[1]) + "]";
    return "";
}

std::string GlslWriter::imageCompoundStore(const ir::Expr* e) {
    // `img[p] op= v` is imageStore(img, p, imageLoad(img, p) op v): the coordinate is written twice, so it
    // must have no effects; %, shifts and logic on floats go through the operators GLSL has for the type.
    const ir::Expr* lhs = e->operands[0];
    std::function<bool(const ir::Expr*)> plain = [&](const ir::Expr* x) {
        switch (x->op) {
            case ExprOp::ConstInt: case ExprOp::ConstFloat: case ExprOp::LocalRef: case ExprOp::ParamRef:
            case ExprOp::GlobalRef: return true;
            case ExprOp::Field: case ExprOp::Swizzle: case ExprOp::Convert: case ExprOp::Splat: case ExprOp::Index:
            case ExprOp::Binary: case ExprOp::Unary: case ExprOp::Construct:
                for (const ir::Expr* o : x->operands)
                    if (!plain(o)) return false;
                return true;
            default: return false;
        }
    };
    if (!plain(lhs->operands[1]))
        return unsupported(e->loc, "compound assignment to a storage image element at a coordinate with effects");
    std::string op(ast::assignOpSpelling(e->assignOp));
    op.pop_back();  // "+=" -> "+"
    if (e->assignOp == ast::AssignOp::Mod)
        return unsupported(e->loc, "`%=` on a storage image element");
    const std::string value = "(" + resourceIndex(lhs, nullptr) + " " + op + " " + operand(e->operands[1]) + ")";
    return resourceIndex(lhs, nullptr, &value);
}

bool GlslWriter::writesTransposedField(const ir::Expr* lhs) const {
    for (const ir::Expr* at = lhs; at->op == ExprOp::Field || at->op == ExprOp::Index || at->op == ExprOp::Swizzle;
         at = at->operands[0])
        if (isTransposedField(at) || isTransposedArrayField(at)) return true;
    return false;
}

std::string GlslWriter::transposedFieldStore(const ir::Expr* e) {
    // A column_major field is stored as the transposed GLSL matrix (GlslDecls.cpp): the whole matrix is stored
    // through transpose(), one element `m[r][c]` as the stored `[c][r]`; a row or a swizzle of one has no
    // single GLSL l-value.
    const ir::Expr* lhs = e->operands[0];
    std::string target;
    bool whole = false;
    if (std::string m = transposedStorage(lhs); !m.empty()) {
        target = m;
        whole = true;
    } else if (lhs->op == ExprOp::Index && lhs->operands[0]->op == ExprOp::Index &&
               !(m = transposedStorage(lhs->operands[0]->operands[0])).empty()) {
        target = m + "[" + expr(lhs->operands[1]) + "][" + expr(lhs->operands[0]->operands[1]) + "]";
    } else {
        return unsupported(e->loc, "writing a row or a swizzle of a column_major field");
    }
    if (e->op == ExprOp::IncDec) {
        if (whole) return unsupported(e->loc, "incrementing a whole column_major matrix");
        switch (e->unaryOp) {
            case ast::UnaryOp::PreIncrement: return "++" + target;
            case ast::UnaryOp::PreDecrement: return "--" + target;
            case ast::UnaryOp::PostIncrement: return target + "++";
            default: return target + "--";
        }
    }
    const ir::Expr* value = e->operands[1];
    const std::string op(ast::assignOpSpelling(e->assignOp));
    if (whole) {
        const bool matrixValue = value->type && value->type->kind == TypeKind::Matrix;
        if (matrixValue && (e->assignOp == ast::AssignOp::Assign || e->assignOp == ast::AssignOp::Add ||
                            e->assignOp == ast::AssignOp::Sub))
            return target + " " + op + " transpose(" + expr(value) + ")";
        if (!matrixValue && (e->assignOp == ast::AssignOp::Mul || e->assignOp == ast::AssignOp::Div))
            return target + " " + op + " " + expr(value);
        return unsupported(e->loc, "this compound assignment to a column_major field");
    }
    if (e->assignOp == ast::AssignOp::Mod) return unsupported(e->loc, "`%=` on an element of a column_major field");
    return target + " " + op + " " + expr(value);
}

}  // namespace facet::compiler::targets
