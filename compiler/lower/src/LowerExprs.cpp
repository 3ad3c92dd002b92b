// Lowering of expressions: names to IR entities, implicit conversions made explicit, calls split into direct
// calls, witness calls, intrinsics, resource methods and constructions.
#include <algorithm>
#include <functional>
#include <utility>

#include "LowererImpl.h"
#include "facet/compiler/ast/Members.h"
#include "facet/compiler/sema/Conversions.h"

namespace facet::compiler::lower {

namespace {

bool isSymbolicType(const Type* t) {
    return t && (t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This ||
                 t->hasSymbolicDims());
}

bool isBlock(const Type* t) { return t && t->kind == TypeKind::Resource && sema::isBlockResource(t->resource) && t->element; }

Expr* stripParens(Expr* e) {
    while (auto* p = e->as<ParenExpr>()) e = p->inner;
    return e;
}

int swizzleComponent(char c) {
    switch (c) {
        case 'x': case 'r': return 0;
        case 'y': case 'g': return 1;
        case 'z': case 'b': return 2;
        case 'w': case 'a': return 3;
        default: return -1;
    }
}

}  // namespace

ir::Expr* Lowerer::newExpr(ExprOp op, Type* type, const Node& at) { return m_module->newExpr(op, type, at.span.begin); }

ir::Expr* Lowerer::unsupported(const Node& at, const std::string& what, Type* type) {
    m_diagnostics.report(DiagCode::NotAvailableYet, at.span, "code generation does not support " + what + " yet");
    return type ? m_module->newExpr(ExprOp::ConstInt, type, at.span.begin) : nullptr;
}

ir::Expr* Lowerer::constInt(int64_t value, Type* type, SourceLoc loc) {
    ir::Expr* e = m_module->newExpr(ExprOp::ConstInt, type, loc);
    e->intValue = value;
    return e;
}

ir::Expr* Lowerer::coerce(ir::Expr* e, Type* to) {
    if (!e || !to || e->type == to || to->isError() || !e->type || e->type->isError()) return e;
    Type* from = e->type;
    auto wrap = [&](ExprOp op, ir::Expr* operand, Type* type) {
        ir::Expr* w = m_module->newExpr(op, type, operand->loc);
        w->operands.push_back(operand);
        return w;
    };
    // A ParameterBlock<T> or ConstantBuffer<T> read as the T it holds (sema's block-to-element conversion).
    if (isBlock(from) && from->element == to) return wrap(ExprOp::Deref, e, to);
    // A value boxed in an interface-typed value, whatever its type (a generic one is refused when boxed).
    if (to->kind == TypeKind::Interface) return wrap(ExprOp::Convert, e, to);
    // A struct read as the struct it inherits from: its base part (a field access, so still assignable).
    if (StructDecl* target = structOf(to); target && structOf(from) && structOf(from) != target)
        if (ir::Expr* base = upcast(e, target)) return base;
    // A scalar widened to a vector whose size is a generic value parameter (`vector<float, N> * s`) is a
    // Splat of that symbolic type; specialization makes it concrete. Same-shape element conversions too.
    const bool symbolicShape = (to->kind == TypeKind::Vector || to->kind == TypeKind::Matrix) && to->hasSymbolicDims();
    if (symbolicShape && from->kind == TypeKind::Scalar && !isSymbolicType(from))
        return wrap(ExprOp::Splat, coerce(e, m_types.scalar(to->scalar)), to);
    if (symbolicShape && from->kind == to->kind && from->hasSymbolicDims() && from->symCols == to->symCols &&
        from->symRows == to->symRows && from->rows == to->rows && from->cols == to->cols && from->scalar != to->scalar)
        return wrap(ExprOp::Convert, e, to);
    // A number converted to a generic T or back (`T(1)`, `float(t)`: the core interfaces' conversions) is an
    // explicit Convert that specialization makes concrete.
    const bool genericFrom = isSymbolicType(from) && !from->hasSymbolicDims();
    const bool genericTo = isSymbolicType(to) && !to->hasSymbolicDims();
    if ((genericFrom && to->kind == TypeKind::Scalar) || (genericTo && from->kind == TypeKind::Scalar))
        return wrap(ExprOp::Convert, e, to);
    if (isSymbolicType(e->type) || isSymbolicType(to)) return e;
    if (to->isNumericShape() && from->isNumericShape()) {
        if (from->kind == TypeKind::Scalar && to->kind != TypeKind::Scalar)
            return wrap(ExprOp::Splat, coerce(e, m_types.scalar(to->scalar)), to);
        if (from->kind == TypeKind::Vector && (to->kind == TypeKind::Scalar || (to->kind == TypeKind::Vector && to->cols < from->cols))) {
            // HLSL truncates vectors implicitly (with a warning): keep the leading components.
            const uint32_t n = to->kind == TypeKind::Scalar ? 1 : to->cols;
            ir::Expr* s = wrap(ExprOp::Swizzle, e, n == 1 ? m_types.scalar(from->scalar) : m_types.vector(from->scalar, n));
            s->index = n;
            for (uint32_t i = 0; i < n; ++i) s->swizzle[i] = uint8_t(i);
            return coerce(s, to);
        }
    }
    return wrap(ExprOp::Convert, e, to);
}

ir::Expr* Lowerer::thisRef(SourceLoc loc) {
    if (m_inline) return inlinedThis(loc);  // `this` in an inlined `ref` accessor is the accessed object
    if (m_inFieldDefault) return nullptr;  // a field's default value is lowered where no `this` of its struct is
    if (m_constructed) {
        ir::Expr* e = m_module->newExpr(ExprOp::LocalRef, m_constructed->type, loc);
        e->local = m_constructed;
        return e;
    }
    if (!m_function || m_function->params.empty() || !m_function->params[0].isThis) return nullptr;
    ir::Expr* e = m_module->newExpr(ExprOp::ParamRef, m_function->params[0].type, loc);
    e->index = 0;
    return e;
}

bool Lowerer::constantValue(Expr* expr, int64_t& value) {
    expr = stripParens(expr);
    if (auto* i = expr->as<IntLiteralExpr>()) return value = int64_t(i->value), true;
    if (auto* b = expr->as<BoolLiteralExpr>()) return value = b->value, true;
    if (auto* u = expr->as<UnaryExpr>(); u && u->op == UnaryOp::Minus && constantValue(u->operand, value))
        return value = -value, true;
    if (Decl* d = m_checker.resolvedDecl(expr); d && d->checked && d->checked->value.isConst())
        return value = d->checked->value.value, true;
    return false;
}

ir::Expr* Lowerer::zeroValue(Type* type, SourceLoc loc) {
    if (!type) return nullptr;
    if (type->kind == TypeKind::Scalar || type->kind == TypeKind::Enum) {
        if (type->kind == TypeKind::Scalar && ast::isFloatScalar(type->scalar)) return m_module->newExpr(ExprOp::ConstFloat, type, loc);
        return constInt(0, type, loc);
    }
    if (type->kind == TypeKind::Vector || type->kind == TypeKind::Matrix) {
        ir::Expr* s = m_module->newExpr(ExprOp::Splat, type, loc);
        s->operands.push_back(zeroValue(m_types.scalar(type->scalar), loc));
        return s;
    }
    ir::Expr* c = m_module->newExpr(ExprOp::Construct, type, loc);
    if (type->kind == TypeKind::Array && type->count.isConst()) {
        for (int64_t i = 0; i < type->count.value; ++i) c->operands.push_back(zeroValue(type->element, loc));
        return c;
    }
    if (StructDecl* s = structOf(type)) {
        ir::StructDef* def = m_module->structOf[s];
        Substitution subst;
        for (size_t i = 0; def && i < def->generics.size() && i < type->args.size(); ++i)
            subst.map.push_back({def->generics[i].decl, type->args[i]});
        if (def)
            for (const ir::Field& f : def->fields) c->operands.push_back(zeroValue(m_checker.substitute(f.type, subst), loc));
        return c;
    }
    return c;  // a type without a zero value (a resource): an empty construct the validator reports
}

ir::Expr* Lowerer::lowerName(Expr* expr, Decl* decl) {
    if (!decl) return unsupported(*expr, "this name", expr->type);
    if (ir::Expr* e = inlinedArgument(decl)) return e;
    if (decl->is<PropertyDecl>()) return lowerAccessorRead(AccessorUse{expr, decl, nullptr, {}});  // `hi` inside its type
    if (auto it = m_params.find(decl); it != m_params.end()) {
        ir::Expr* e = newExpr(ExprOp::ParamRef, m_function->params[it->second].type, *expr);
        e->index = it->second;
        return e;
    }
    if (auto it = m_locals.find(decl); it != m_locals.end()) {
        ir::Expr* e = newExpr(ExprOp::LocalRef, it->second->type, *expr);
        e->local = it->second;
        return e;
    }
    if (auto it = m_module->globalOf.find(decl); it != m_module->globalOf.end()) {
        ir::Expr* e = newExpr(ExprOp::GlobalRef, it->second->type, *expr);
        e->global = it->second;
        // A static member of a generic struct is one per application (`PlusOne<Two>.value`): named inside the
        // struct, it is the struct's own parameters' (lowerMember puts the applied arguments instead).
        if (auto* owner = decl->parent ? decl->parent->as<StructDecl>() : nullptr; owner && owner->generics)
            for (Decl* p : owner->generics->params) {
                GenericArg a;
                if (auto* tp = p->as<GenericTypeParamDecl>()) a.type = m_types.genericParam(tp);
                else a.value = IntVal::ofParam(p->as<GenericValueParamDecl>());
                e->genericArgs.push_back(a);
            }
        if (!e->genericArgs.empty() && expr->type && !expr->type->isError()) e->type = expr->type;  // as seen here
        return e;
    }
    if (decl->is<EnumCaseDecl>() && decl->checked) return constInt(decl->checked->value.value, expr->type, expr->span.begin);
    if (auto* value = decl->as<GenericValueParamDecl>()) {
        if (decl->checked && decl->checked->value.isConst()) return constInt(decl->checked->value.value, expr->type, expr->span.begin);
        ir::Expr* e = newExpr(ExprOp::GenericValue, expr->type, *expr);
        e->decl = value;
        return e;
    }
    if (auto* var = decl->as<VarDecl>(); var && var->parent && (var->parent->is<StructDecl>() || var->parent->is<ExtensionDecl>())) {
        // A field named without `this.` inside a member function.
        ir::Expr* self = thisRef(expr->span.begin);
        int index = self ? fieldIndex(structOf(self->type), var) : -1;
        if (index < 0 && self)  // a field of a base struct
            if (auto* owner = var->parent->as<StructDecl>(); owner && (self = upcast(self, owner)))
                index = fieldIndex(owner, var);
        if (index < 0) return unsupported(*expr, "this field access", expr->type);
        ir::Expr* e = newExpr(ExprOp::Field, expr->type, *expr);
        e->index = uint32_t(index);
        e->name = var->name.text();
        e->operands.push_back(self);
        return e;
    }
    return unsupported(*expr, "a reference to '" + nameOf(decl) + "'", expr->type);
}

ir::Expr* Lowerer::lowerMember(Expr* expr, Expr* base, Identifier member) {
    if (isOptionalType(base->type)) {
        // `o.hasValue`, `o.value`: read from its representation by LowerExistentials.cpp.
        ir::Expr* e = newExpr(ExprOp::Intrinsic, expr->type, *expr);
        e->name = member.text() == "hasValue" ? "$optional.hasValue" : "$optional.value";
        e->operands.push_back(lowerExpr(base));
        return e;
    }
    Decl* decl = m_checker.resolvedDecl(expr);
    if (decl && decl->is<VarDecl>() && decl->modifiers.has(ModifierKind::Static) && decl->parent &&
        decl->parent->is<InterfaceDecl>() && base->type) {
        // `T.value` of a `static const` requirement: the conformer's constant, found at specialization.
        ir::Expr* e = newExpr(ExprOp::WitnessCall, expr->type, *expr);
        e->decl = decl;
        e->iface = static_cast<InterfaceDecl*>(decl->parent);
        e->subject = base->type->kind == TypeKind::TypeOf ? base->type->element : base->type;
        e->ifaceArgs = m_checker.interfaceArgsOf(e->subject, e->iface);
        return e;
    }
    if (decl && (decl->is<EnumCaseDecl>() || decl->is<GenericValueParamDecl>() ||
                 (decl->is<VarDecl>() && m_module->globalOf.count(decl)))) {
        ir::Expr* e = lowerName(expr, decl);
        Type* owner = base->type && base->type->kind == TypeKind::TypeOf ? base->type->element : base->type;
        if (e && e->op == ExprOp::GlobalRef && !e->genericArgs.empty() && owner && owner->kind == TypeKind::Struct &&
            owner->decl == decl->parent)
            e->genericArgs = owner->args;
        return e;
    }
    if (base->type && (base->type->kind == TypeKind::TypeOf || base->type->kind == TypeKind::Namespace)) {
        if (!decl && (member.text() == "maxValue" || member.text() == "minValue")) {
            // IRangedValue's `T.maxValue`: an intrinsic of the type, a constant once specialization knows it.
            ir::Expr* e = newExpr(ExprOp::Intrinsic, expr->type, *expr);
            e->name = member.text() == "maxValue" ? "__maxValue" : "__minValue";
            return e;
        }
        return decl ? lowerName(expr, decl) : unsupported(*expr, "this static member", expr->type);
    }
    if (decl && decl->is<PropertyDecl>()) return lowerAccessorRead(AccessorUse{expr, decl, base, {}});
    ir::Expr* b = lowerExpr(base);
    if (isBlock(b->type)) {
        ir::Expr* d = newExpr(ExprOp::Deref, b->type->element, *expr);
        d->operands.push_back(b);
        b = d;
    }
    if (auto* var = decl ? decl->as<VarDecl>() : nullptr) {
        int index = fieldIndex(structOf(b->type), var);
        if (index < 0)  // a field of a base struct
            if (auto* owner = var->parent ? var->parent->as<StructDecl>() : nullptr)
                if (ir::Expr* base = upcast(b, owner)) {
                    b = base;
                    index = fieldIndex(owner, var);
                }
        if (index < 0) return unsupported(*expr, "the field '" + nameOf(var) + "' here", expr->type);
        ir::Expr* e = newExpr(ExprOp::Field, expr->type, *expr);
        e->index = uint32_t(index);
        e->name = var->name.text();
        e->operands.push_back(b);
        return e;
    }
    if (b->type && (b->type->kind == TypeKind::Vector || b->type->kind == TypeKind::Scalar)) {
        std::string_view letters = member.text();
        ir::Expr* e = newExpr(ExprOp::Swizzle, expr->type, *expr);
        e->index = uint32_t(letters.size());
        for (size_t i = 0; i < letters.size() && i < 4; ++i) e->swizzle[i] = uint8_t(std::max(0, swizzleComponent(letters[i])));
        e->operands.push_back(b);
        return e;
    }
    if (b->type && b->type->kind == TypeKind::Matrix && isMatrixSwizzle(expr))
        return lowerMatrixSwizzle(static_cast<MemberExpr*>(expr));
    if (decl && decl->is<PropertyDecl>()) return lowerAccessorRead(AccessorUse{expr, decl, base, {}});
    return unsupported(*expr, "the member '" + std::string(member.text()) + "'", expr->type);
}

ir::Expr* Lowerer::lowerBinary(BinaryExpr* expr) {
    if (const CallExpr* call = m_checker.operatorCall(expr)) return lowerCall(const_cast<CallExpr*>(call));
    ir::Expr* a = lowerExpr(expr->lhs);
    ir::Expr* b = lowerExpr(expr->rhs);
    ir::Expr* e = newExpr(ExprOp::Binary, expr->type, *expr);
    e->binaryOp = expr->op;
    switch (expr->op) {
        case BinaryOp::Comma:
            e->op = ExprOp::Comma;
            break;
        case BinaryOp::LogicalAnd:
        case BinaryOp::LogicalOr:
            a = coerce(a, m_types.withElement(a->type->isNumericShape() ? a->type : m_types.boolType(), ScalarKind::Bool));
            b = coerce(b, m_types.withElement(b->type->isNumericShape() ? b->type : m_types.boolType(), ScalarKind::Bool));
            break;
        case BinaryOp::Less:
        case BinaryOp::Greater:
        case BinaryOp::LessEqual:
        case BinaryOp::GreaterEqual:
        case BinaryOp::Equal:
        case BinaryOp::NotEqual: {
            Type* common = (a->type->isNumericShape() && b->type->isNumericShape())
                               ? sema::commonNumericType(m_types, a->type, b->type, false)
                               : a->type;
            if (common) {
                a = coerce(a, common);
                b = coerce(b, common);
            }
            break;
        }
        default:
            a = coerce(a, expr->type);
            b = coerce(b, expr->type);
            break;
    }
    e->operands = {a, b};
    return e;
}

ir::Expr* Lowerer::lowerUnary(UnaryExpr* expr, bool discarded) {
    if (const CallExpr* call = m_checker.operatorCall(expr)) return lowerCall(const_cast<CallExpr*>(call));
    const bool incDec = expr->op == UnaryOp::PreIncrement || expr->op == UnaryOp::PreDecrement ||
                        expr->op == UnaryOp::PostIncrement || expr->op == UnaryOp::PostDecrement;
    if (incDec) {
        // ++/-- of a property or subscript: its setter with the getter's value plus or minus one.
        if (auto use = accessorUse(expr->operand); use && !findAccessor(use->member, AccessorKind::Ref)) {
            const bool up = expr->op == UnaryOp::PreIncrement || expr->op == UnaryOp::PostIncrement;
            return lowerAccessorWrite(*use, expr, up ? BinaryOp::Add : BinaryOp::Sub, nullptr, nullptr, discarded);
        }
        if (rejectAccessorReference(expr->operand, "incrementing or decrementing a value")) return constInt(0, expr->type, expr->span.begin);
    }
    ir::Expr* operand = lowerExpr(expr->operand);
    switch (expr->op) {
        case UnaryOp::PreIncrement:
        case UnaryOp::PreDecrement:
        case UnaryOp::PostIncrement:
        case UnaryOp::PostDecrement: {
            ir::Expr* e = newExpr(ExprOp::IncDec, operand->type, *expr);
            e->unaryOp = expr->op;
            e->operands.push_back(operand);
            return e;
        }
        case UnaryOp::Plus: return coerce(operand, expr->type);
        default: {
            ir::Expr* e = newExpr(ExprOp::Unary, expr->type, *expr);
            e->unaryOp = expr->op;
            e->operands.push_back(coerce(operand, expr->type));
            return e;
        }
    }
}

ir::Expr* Lowerer::lowerAssign(AssignExpr* expr, bool discarded) {
    const CallExpr* overloaded = m_checker.operatorCall(expr);
    const bool explicitCompound = overloaded && overloaded->resolvedDecl && overloaded->resolvedDecl->name.text().size() >= 2 &&
                                  overloaded->resolvedDecl->name.text().back() == '=' && expr->op != AssignOp::Assign;
    if (explicitCompound) {
        // `a += b` through a declared `operator+=`: that call is the whole assignment.
        if (rejectAccessorReference(expr->lhs, "a compound assignment through an operator function")) return unsupported(*expr, "it", expr->type);
        ir::Expr* call = lowerCall(const_cast<CallExpr*>(overloaded));
        if (!discarded && call->type != expr->type) return unsupported(*expr, "the value of a compound assignment through an operator function that returns another type", expr->type);
        return call;
    }
    static constexpr BinaryOp kBinary[] = {BinaryOp::Add, BinaryOp::Add, BinaryOp::Sub, BinaryOp::Mul, BinaryOp::Div, BinaryOp::Mod,
                                           BinaryOp::Shl, BinaryOp::Shr, BinaryOp::BitAnd, BinaryOp::BitOr, BinaryOp::BitXor};
    if (auto use = accessorUse(expr->lhs); use && !findAccessor(use->member, AccessorKind::Ref)) {
        std::optional<BinaryOp> combine;
        if (expr->op != AssignOp::Assign) combine = kBinary[size_t(expr->op)];
        return lowerAccessorWrite(*use, expr, combine, expr->rhs, overloaded, discarded);
    }
    if (rejectAccessorReference(expr->lhs, "assigning to part of a value")) return unsupported(*expr, "it", expr->type);
    if (overloaded) {
        // `a += b` through `operator+`: `a = a + b`, which reads `a` again.
        if (hasSideEffects(expr->lhs)) return unsupported(*expr, "a compound assignment through an operator function to a target with side effects", expr->type);
        ir::Expr* target = lowerExpr(expr->lhs);
        ir::Expr* e = newExpr(ExprOp::Assign, target->type, *expr);
        e->assignOp = AssignOp::Assign;
        e->operands = {target, coerce(lowerCall(const_cast<CallExpr*>(overloaded)), target->type)};
        return e;
    }
    ir::Expr* lhs = lowerExpr(expr->lhs);
    if (lhs->op == ExprOp::Construct && isMatrixSwizzle(stripParens(expr->lhs)))  // statements go elsewhere
        return unsupported(*expr, "assigning several matrix elements inside an expression", lhs->type);
    ir::Expr* e = newExpr(ExprOp::Assign, lhs->type, *expr);
    e->assignOp = expr->op;
    e->operands = {lhs, lowerAs(expr->rhs, lhs->type)};
    return e;
}

ir::Expr* Lowerer::lowerExpr(Expr* expr) {
    // Whether the statement around this expression drops its value (only the outermost expression's).
    const bool discarded = std::exchange(m_discardValue, false);
    switch (expr->kind) {
        case NodeKind::ParenExpr: return lowerExpr(static_cast<ParenExpr*>(expr)->inner);
        case NodeKind::IntLiteralExpr: return constInt(int64_t(static_cast<IntLiteralExpr*>(expr)->value), expr->type, expr->span.begin);
        case NodeKind::BoolLiteralExpr: return constInt(static_cast<BoolLiteralExpr*>(expr)->value, expr->type, expr->span.begin);
        case NodeKind::FloatLiteralExpr: {
            ir::Expr* e = newExpr(ExprOp::ConstFloat, expr->type, *expr);
            e->floatValue = static_cast<FloatLiteralExpr*>(expr)->value;
            return e;
        }
        case NodeKind::NameExpr:
            if (isOptionalType(expr->type) && !m_checker.resolvedDecl(expr))
                return newExpr(ExprOp::Construct, expr->type, *expr);  // `none`: filled in by LowerExistentials.cpp
            return lowerName(expr, m_checker.resolvedDecl(expr));
        case NodeKind::ThisExpr: {
            ir::Expr* self = thisRef(expr->span.begin);
            return self ? self : unsupported(*expr, "`this` here", expr->type);
        }
        case NodeKind::MemberExpr: {
            auto* m = static_cast<MemberExpr*>(expr);
            return lowerMember(expr, m->base, m->member);
        }
        case NodeKind::StaticMemberExpr: {
            auto* m = static_cast<StaticMemberExpr*>(expr);
            return lowerMember(expr, m->base, m->member);
        }
        case NodeKind::IndexExpr: {
            auto* ix = static_cast<IndexExpr*>(expr);
            if (auto use = accessorUse(expr)) return lowerAccessorRead(*use);  // a `__subscript`
            ir::Expr* e = newExpr(ExprOp::Index, expr->type, *expr);
            ir::Expr* base = lowerExpr(ix->base);
            ir::Expr* index = ix->index ? lowerExpr(ix->index) : nullptr;
            if (!index) return unsupported(*expr, "an index expression without an index", expr->type);
            // Textures and images take integer vectors (`image[uint2(x, y)]`); everything else one integer.
            const bool vectorIndex = base->type && base->type->kind == TypeKind::Resource &&
                                     index->type->kind == TypeKind::Vector && ast::isIntegerScalar(index->type->scalar);
            if (!(index->type->kind == TypeKind::Scalar && ast::isIntegerScalar(index->type->scalar)) && !vectorIndex)
                index = coerce(index, m_types.intType());
            e->operands = {base, index};
            return e;
        }
        case NodeKind::CallExpr: return lowerCall(static_cast<CallExpr*>(expr));
        case NodeKind::UnaryExpr: return lowerUnary(static_cast<UnaryExpr*>(expr), discarded);
        case NodeKind::BinaryExpr: {
            auto* b = static_cast<BinaryExpr*>(expr);
            if (b->op == BinaryOp::Comma && discarded && !m_checker.operatorCall(b)) {
                // `a = 1, b.p = 2` as a statement: both sides' values are dropped.
                ir::Expr* e = newExpr(ExprOp::Comma, expr->type, *expr);
                m_discardValue = true;
                ir::Expr* lhs = lowerExpr(b->lhs);
                m_discardValue = true;
                e->operands = {lhs, lowerExpr(b->rhs)};
                return e;
            }
            return lowerBinary(b);
        }
        case NodeKind::AssignExpr: return lowerAssign(static_cast<AssignExpr*>(expr), discarded);
        case NodeKind::ConditionalExpr: {
            auto* c = static_cast<ConditionalExpr*>(expr);
            ir::Expr* e = newExpr(ExprOp::Select, expr->type, *expr);
            ir::Expr* condition = lowerExpr(c->condition);
            condition = coerce(condition, m_types.withElement(condition->type->isNumericShape() ? condition->type : m_types.boolType(), ScalarKind::Bool));
            e->operands = {condition, lowerAs(c->thenExpr, expr->type), lowerAs(c->elseExpr, expr->type)};
            return e;
        }
        case NodeKind::CastExpr: {
            auto* c = static_cast<CastExpr*>(expr);
            int64_t value = 1;
            // `(S)0` is `S s = {}` (Slang, SP#004): S's `__init()`, else its members' defaults.
            if (structOf(expr->type) && constantValue(c->operand, value) && value == 0) return defaultValue(expr->type, expr->span.begin);
            return lowerAs(c->operand, expr->type);
        }
        case NodeKind::InitListExpr:
            if (auto* call = static_cast<InitListExpr*>(expr)->construction) return lowerCall(call);
            return unsupported(*expr, "an initializer list outside a declaration", expr->type);
        case NodeKind::StringLiteralExpr: return unsupported(*expr, "strings", expr->type);
        case NodeKind::TypeTestExpr: {
            // `v is T` on an interface-typed value: a test of its conformance ID (LowerExistentials.cpp).
            auto* test = static_cast<TypeTestExpr*>(expr);
            Type* valueType = test->value->type;
            if (!valueType || valueType->kind != TypeKind::Interface)
                return unsupported(*expr, test->isAs ? "`as` on a generic value" : "`is` on a generic value", expr->type);
            ir::Expr* e = newExpr(ExprOp::Intrinsic, expr->type, *expr);
            e->name = test->isAs ? "$as" : "$is";
            e->subject = test->targetType->type && test->targetType->type->kind == TypeKind::TypeOf ? test->targetType->type->element
                                                                                                     : test->targetType->type;
            e->operands.push_back(lowerExpr(test->value));
            return e;
        }
        default: return unsupported(*expr, std::string("the expression ") + std::string(nodeKindName(expr->kind)), expr->type);
    }
}

}  // namespace facet::compiler::lower
