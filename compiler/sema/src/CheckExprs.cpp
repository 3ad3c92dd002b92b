// Expressions other than calls: literals, names, members (fields, methods, swizzles, member types through
// bounds), indexing, operators with HLSL's conversions and scalar-to-vector promotion, casts, initialiser
// lists. Every expression gets a type; the error type after a diagnostic, which suppresses follow-on errors.
#include <algorithm>

#include "CheckerImpl.h"
#include "facet/compiler/ast/Members.h"

namespace facet::compiler::sema {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

Type* Checker::checkExpr(Expr* expr) {
    if (exprDepth >= kMaxExprDepth) {
        reportExprDepth(*expr);
        return expr->type = types.errorType();
    }
    if (exprDepth == 0) exprDepthReported = false;
    ++exprDepth;
    Type* t = checkExprInner(expr);
    --exprDepth;
    reportTypeDepth(*expr);
    if (t == nullptr) t = types.errorType();
    expr->type = t;
    return t;
}

void Checker::reportExprDepth(const Expr& at) {
    if (!exprDepthReported)
        error(DiagCode::NestingTooDeep, at,
              "expression nested too deeply to check (limit of " + std::to_string(kMaxExprDepth) + " levels)");
    exprDepthReported = true;
}

void Checker::reportTypeDepth(const Expr& at) {
    if (types.tooDeepCount() == typeDepthSeen) return;
    typeDepthSeen = types.tooDeepCount();
    error(DiagCode::NestingTooDeep, at,
          "type nested too deeply (limit of " + std::to_string(TypeContext::kMaxTypeDepth) + " levels)");
}

Type* Checker::checkValue(Expr* expr) {
    Type* t = checkExpr(expr);
    if (t->kind == TypeKind::TypeOf || t->kind == TypeKind::Namespace || t->kind == TypeKind::Overloads) {
        error(DiagCode::NotAValue, *expr,
              t->kind == TypeKind::Overloads ? "a function name is not a value; call it"
                                             : quoted(typeName(t)) + " is a type or namespace, not a value");
        return expr->type = types.errorType();
    }
    return t;
}

Type* Checker::valueTypeOfDecl(Decl* decl, const Substitution& subst, const Node&) {
    if (auto* var = decl->as<VarDeclBase>()) {
        resolveHeader(var);
        return substitute(info(var).type, subst);
    }
    if (decl->is<GenericValueParamDecl>()) {
        resolveHeader(decl);
        return info(decl).type;
    }
    if (decl->is<EnumCaseDecl>()) {
        resolveHeader(decl);
        return info(decl).type;
    }
    if (decl->is<PropertyDecl>()) {
        resolveHeader(decl);
        return substitute(info(decl).type, subst);
    }
    if (decl->is<CallableDecl>()) return types.overloads();
    if (decl->is<NamespaceDecl>()) return types.namespaceType(decl);
    if (decl->is<ModuleReferenceDecl>()) return types.errorType();
    return types.typeOf(typeOfTypeDecl(decl, subst));
}

Type* Checker::checkExprInner(Expr* expr) {
    switch (expr->kind) {
        case NodeKind::IntLiteralExpr: {
            auto* lit = static_cast<IntLiteralExpr*>(expr);
            std::string_view s = lit->suffix();
            bool u = s.find('u') != std::string_view::npos || s.find('U') != std::string_view::npos;
            bool l = s.find('l') != std::string_view::npos || s.find('L') != std::string_view::npos;
            if (l) return types.scalar(u ? ScalarKind::UInt64 : ScalarKind::Int64);
            return u ? types.uintType() : types.intType();
        }
        case NodeKind::FloatLiteralExpr: {
            char s = static_cast<FloatLiteralExpr*>(expr)->suffix;
            return types.scalar(s == 'h' ? ScalarKind::Half : s == 'l' ? ScalarKind::Double : ScalarKind::Float);
        }
        case NodeKind::BoolLiteralExpr: return types.boolType();
        case NodeKind::StringLiteralExpr: return types.resource(ResourceKind::String, nullptr);
        case NodeKind::ErrorExpr: return types.errorType();
        case NodeKind::ParenExpr: return checkExpr(static_cast<ParenExpr*>(expr)->inner);
        case NodeKind::NameExpr: {
            auto* name = static_cast<NameExpr*>(expr);
            Found f = lookupName(name->name.text());
            if (f.empty() && name->name.text() == "none") return noneType();  // Slang's empty Optional
            if (f.empty()) {
                if (!reportDerivativeRequest(*expr, name->name.text()))
                    error(DiagCode::UndeclaredIdentifier, *expr, "undeclared identifier " + quoted(name->name.text()));
                return types.errorType();
            }
            if (!f.decls.empty()) {
                resolved[expr] = f.decls[0];
                if (f.decls[0]->is<PropertyDecl>()) checkReadable(expr, f.decls[0]);  // `hi` inside its struct
                return valueTypeOfDecl(f.decls[0], f.subst, *expr);
            }
            if (f.builtinType) return types.typeOf(f.builtinType);
            return types.overloads();  // an intrinsic
        }
        case NodeKind::ThisExpr:
            for (Scope* s = scope; s; s = s->parent)
                if (s->selfType) return s->selfType;
            error(DiagCode::UndeclaredIdentifier, *expr, "'this' is only available inside a type's members");
            return types.errorType();
        case NodeKind::ThisTypeExpr:
        case NodeKind::ArrayTypeExpr: return types.typeOf(resolveType(expr));
        case NodeKind::GenericAppExpr: {
            if (Type* t = tryResolveType(expr)) return t->isError() ? t : types.typeOf(t);
            // A generic function with explicit arguments: resolved by the call.
            auto* app = static_cast<GenericAppExpr*>(expr);
            Type* base = checkExpr(app->base);
            for (Expr* a : app->args)
                if (!tryResolveType(a)) checkExpr(a);
            return base->isError() ? base : types.overloads();
        }
        case NodeKind::InitListExpr: return checkInitList(static_cast<InitListExpr*>(expr), nullptr);
        case NodeKind::MemberExpr: return checkMember(static_cast<MemberExpr*>(expr));
        case NodeKind::StaticMemberExpr: {
            auto* m = static_cast<StaticMemberExpr*>(expr);
            Type* base = checkExpr(m->base);
            if (base->isError()) return base;
            return memberType(base, m->member, *expr);
        }
        case NodeKind::IndexExpr: return checkIndex(static_cast<IndexExpr*>(expr));
        case NodeKind::CallExpr: return checkCall(static_cast<CallExpr*>(expr));
        case NodeKind::UnaryExpr: return checkUnary(static_cast<UnaryExpr*>(expr));
        case NodeKind::BinaryExpr: return checkBinary(static_cast<BinaryExpr*>(expr));
        case NodeKind::AssignExpr: return checkAssign(static_cast<AssignExpr*>(expr));
        case NodeKind::ConditionalExpr: return checkConditional(static_cast<ConditionalExpr*>(expr));
        case NodeKind::CastExpr: return checkCast(static_cast<CastExpr*>(expr));
        case NodeKind::TypeTestExpr: return checkTypeTest(static_cast<TypeTestExpr*>(expr));
        default: return types.errorType();
    }
}

Type* Checker::memberType(Type* base, Identifier member, const Expr& at) {
    bool staticAccess = base->kind == TypeKind::TypeOf || base->kind == TypeKind::Namespace;
    Type* owner = base->kind == TypeKind::TypeOf ? base->element : base;
    if (owner->isError()) return owner;
    if (!staticAccess && owner->kind == TypeKind::Resource && owner->resource == ResourceKind::Optional)
        return optionalMember(owner, member);
    if (!staticAccess && owner->kind == TypeKind::Resource) {
        if (isBlockResource(owner->resource) && owner->element) return memberType(owner->element, member, at);
        return types.overloads();  // a method of the resource: the call checks it
    }
    Found f = lookupMember(owner, member.text());
    if (f.decls.empty() && staticAccess)
        if (Type* ranged = rangedValue(owner, member.text())) return ranged;  // `T.maxValue`, `int.minValue`
    if (!f.decls.empty()) {
        resolved[&at] = f.decls[0];
        Decl* d = f.decls[0];
        if (auto* assoc = d->as<AssociatedTypeDecl>()) return types.typeOf(normalize(types.associated(owner, assoc)));
        return valueTypeOfDecl(d, f.subst, at);
    }
    SourceSpan span{member.loc, uint32_t(member.text().size())};
    if (hasErrorBound(owner)) return types.errorType();
    if (owner->kind == TypeKind::GenericParam || owner->kind == TypeKind::Associated || owner->kind == TypeKind::This) {
        std::vector<InterfaceDecl*> bounds;
        conformances(owner, bounds);
        std::string list;
        for (InterfaceDecl* i : bounds) list += (list.empty() ? "" : ", ") + quoted(i->name.text());
        error(DiagCode::MemberNotInBound, span,
              "type " + quoted(typeName(owner)) + " has no member " + quoted(member.text()) +
                  (list.empty() ? ": it has no interface bounds" : ": none of its bounds (" + list + ") declares it"));
    } else {
        error(DiagCode::NoSuchMember, span, quoted(typeName(owner)) + " has no member named " + quoted(member.text()));
    }
    return types.errorType();
}

Type* Checker::checkMember(MemberExpr* expr) {
    Type* base = checkExpr(expr->base);
    if (base->isError()) return base;
    if (base->kind == TypeKind::Scalar || base->kind == TypeKind::Vector || base->kind == TypeKind::Matrix)
        return checkSwizzle(expr, base);
    Type* t = memberType(base, expr->member, *expr);
    if (Decl* d = expr->resolvedDecl; d && d->is<PropertyDecl>()) checkReadable(expr, d);
    return t;
}

Type* Checker::checkSwizzle(MemberExpr* expr, Type* base) {
    std::string_view s = expr->member.text();
    SourceSpan span{expr->member.loc, uint32_t(s.size())};
    auto bad = [&](const std::string& why) {
        error(DiagCode::InvalidSwizzle, span, "invalid swizzle " + quoted(s) + " on " + quoted(typeName(base)) + ": " + why);
        return types.errorType();
    };
    if (base->kind == TypeKind::Matrix) {
        // `_m00_m11` (zero-based) or `_11_22` (one-based) elements.
        uint32_t count = 0;
        size_t i = 0;
        while (i < s.size()) {
            bool zero = s.substr(i, 2) == "_m";
            size_t digits = i + (zero ? 2 : 1);
            if (s[i] != '_' || digits + 2 > s.size()) return bad("expected _mRC or _RC elements");
            int r = s[digits] - '0' - (zero ? 0 : 1), c = s[digits + 1] - '0' - (zero ? 0 : 1);
            if (r < 0 || c < 0 || uint32_t(r) >= base->rows || uint32_t(c) >= base->cols) return bad("element out of range");
            ++count;
            i = digits + 2;
        }
        if (count == 0 || count > 4) return bad("one to four elements");
        return count == 1 ? types.scalar(base->scalar) : types.vector(base->scalar, count);
    }
    uint32_t size = base->kind == TypeKind::Vector ? base->cols : 1;
    if (s.empty() || s.size() > 4) return bad("a swizzle has one to four components");
    const char* sets[] = {"xyzw", "rgba"};
    int set = -1;
    for (char ch : s) {
        int found = -1, idx = -1;
        for (int k = 0; k < 2; ++k)
            if (const char* p = std::strchr(sets[k], ch); p && ch) found = k, idx = int(p - sets[k]);
        if (found < 0) return bad(std::string("'") + ch + "' is not a component name");
        if (set >= 0 && found != set) return bad("cannot mix xyzw and rgba components");
        set = found;
        if (uint32_t(idx) >= size) return bad(std::string("component '") + ch + "' is beyond its " + std::to_string(size) + " components");
    }
    return s.size() == 1 ? types.scalar(base->scalar) : types.vector(base->scalar, uint32_t(s.size()));
}

Type* Checker::checkIndex(IndexExpr* expr) {
    Type* base = checkExpr(expr->base);
    if (base->kind == TypeKind::TypeOf) return types.typeOf(resolveType(expr));  // `float[4]`
    // `__subscript`s of a struct, or required by the bounds of a type parameter (several indices, or none).
    if (base->kind == TypeKind::Struct || base->kind == TypeKind::GenericParam || base->kind == TypeKind::Associated ||
        base->kind == TypeKind::This)
        if (Type* t = checkSubscript(expr, base)) return t;
    if (expr->index == nullptr) {
        error(DiagCode::NotIndexable, *expr, "an index is required");
        return types.errorType();
    }
    Type* index = checkValue(expr->index);
    if (base->isError()) return base;
    Type* wantIndex = types.intType();
    Type* result = nullptr;
    switch (base->kind) {
        case TypeKind::Array: result = base->element; break;
        case TypeKind::Vector: result = types.scalar(base->scalar); break;
        case TypeKind::Matrix: result = types.vector(base->scalar, base->cols); break;
        case TypeKind::Resource: result = resourceIndexResult(types, base, wantIndex); break;
        default: break;
    }
    if (result == nullptr) {
        error(DiagCode::NotIndexable, *expr->base, "a value of type " + quoted(typeName(base)) + " cannot be indexed");
        return types.errorType();
    }
    if (wantIndex->kind == TypeKind::Scalar && !(index->isNumericShape() && index->kind == TypeKind::Scalar) && !index->isError())
        error(DiagCode::TypeMismatch, *expr->index, "an index must be an integer, not " + quoted(typeName(index)));
    else if (wantIndex->kind != TypeKind::Scalar)
        requireConvertible(expr->index, index, wantIndex, "index");
    return result;
}

bool Checker::isLValue(Expr* expr) {
    if (expr->type && expr->type->isError()) return true;
    switch (expr->kind) {
        case NodeKind::ParenExpr: return isLValue(static_cast<ParenExpr*>(expr)->inner);
        case NodeKind::ThisExpr: return true;
        case NodeKind::NameExpr:
        case NodeKind::MemberExpr: {
            Decl* target = expr->resolvedDecl;
            if (expr->kind == NodeKind::MemberExpr) {
                auto* m = static_cast<MemberExpr*>(expr);
                Type* b = m->base->type;
                if (b && isOptional(b)) return false;  // `hasValue` and `value` are read-only, as in Slang
                if (b && b->isNumericShape()) {
                    // A swizzle is assignable when its base is and no component repeats; a matrix swizzle's
                    // components are its `_mRC` / `_RC` elements.
                    std::string_view s = m->member.text();
                    if (b->kind == TypeKind::Matrix) {
                        std::vector<int> seen;
                        for (size_t i = 0; i < s.size();) {
                            const bool zeroBased = s.substr(i, 2) == "_m";
                            const size_t d = i + (zeroBased ? 2 : 1);
                            if (d + 2 > s.size()) break;
                            const int off = zeroBased ? 0 : 1;
                            const int element = (s[d] - '0' - off) * 4 + (s[d + 1] - '0' - off);
                            if (std::find(seen.begin(), seen.end(), element) != seen.end()) return false;
                            seen.push_back(element);
                            i = d + 2;
                        }
                        return isLValue(m->base);
                    }
                    for (size_t i = 0; i < s.size(); ++i)
                        if (s.find(s[i], i + 1) != std::string_view::npos) return false;
                    return isLValue(m->base);
                }
                if (target && target->is<PropertyDecl>()) return isWritableMember(target) && isLValue(m->base);
                if (!target || !target->is<VarDecl>()) return false;
                if (target->modifiers.has(ModifierKind::Const) || static_cast<VarDecl*>(target)->syntax == VarSyntax::Let) return false;
                return target->modifiers.has(ModifierKind::Static) || isLValue(m->base);
            }
            if (!target) return false;
            Decl* d = target;
            if (d->is<ParamDecl>()) return !d->modifiers.has(ModifierKind::Const);
            if (d->is<PropertyDecl>()) return isWritableMember(d);  // `hi = 1` inside the property's struct
            if (!d->is<VarDecl>() || d->modifiers.has(ModifierKind::Const)) return false;
            if (static_cast<VarDecl*>(d)->syntax == VarSyntax::Let) return false;
            // Globals are uniform (read-only) unless static or groupshared.
            bool global = d->parent && (d->parent->is<ModuleDecl>() || d->parent->is<NamespaceDecl>() || d->parent->is<CBufferDecl>());
            return !global || d->modifiers.has(ModifierKind::Static) || d->modifiers.has(ModifierKind::Groupshared);
        }
        case NodeKind::StaticMemberExpr: {
            // `S::count = 1`: a static field of a type (its constants and `let`s are not assignable).
            auto* v = expr->resolvedDecl ? expr->resolvedDecl->as<VarDecl>() : nullptr;
            return v && v->modifiers.has(ModifierKind::Static) && !v->modifiers.has(ModifierKind::Const) &&
                   v->syntax != VarSyntax::Let;
        }
        case NodeKind::IndexExpr: {
            auto* idx = static_cast<IndexExpr*>(expr);
            Type* b = idx->base->type;
            if (b && b->kind == TypeKind::Resource) return isRWResource(b->resource);
            if (Decl* target = expr->resolvedDecl)
                if (target->is<SubscriptDecl>()) return isWritableMember(target) && isLValue(idx->base);
            return isLValue(idx->base);
        }
        default: return false;
    }
}

Type* Checker::checkExprAs(Expr* expr, Type* to, const char* what) {
    if (auto* list = expr->as<InitListExpr>()) return checkInitList(list, to);
    Type* from = checkValue(expr);
    requireConvertible(expr, from, to, what);
    return from;
}

void Checker::requireConvertible(Expr* expr, Type* from, Type* to, const char* what) {
    if (from->kind == TypeKind::Struct) resolveHeader(from->decl);  // its base struct, for the conversion to it
    if (valueConversionCost(from, to) < kNoConversion) return;
    error(DiagCode::TypeMismatch, *expr,
          std::string("cannot convert ") + quoted(typeName(from)) + " to " + quoted(typeName(to)) + " in " + what);
}

}  // namespace facet::compiler::sema
