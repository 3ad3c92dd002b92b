// Type expressions to types: names, `M.Pattern`, generic applications (`LightArray<PointLight, 4>`,
// `vector<float, 3>`, `ParameterBlock<M>`), arrays with constant or generic-value sizes, `This`; and the
// compile-time integers those need.
#include <limits>

#include "CheckerImpl.h"
#include "facet/compiler/ast/AstWalk.h"

namespace facet::compiler::sema {

namespace {

bool isTypeDecl(const Decl* d) {
    return d->is<StructDecl>() || d->is<InterfaceDecl>() || d->is<EnumDecl>() || d->is<TypeAliasDecl>() ||
           d->is<AssociatedTypeDecl>() || d->is<GenericTypeParamDecl>();
}

}  // namespace

Type* Checker::typeOfTypeDecl(Decl* decl, const Substitution& subst) {
    // An interface named as a type is the interface itself; `This` is only what `this` is inside it.
    if (auto* iface = decl->as<InterfaceDecl>()) return types.declType(TypeKind::Interface, iface);
    if (auto* agg = decl->as<AggregateDecl>()) return substitute(selfTypeOf(agg), subst);
    if (auto* alias = decl->as<TypeAliasDecl>()) {
        resolveHeader(alias);
        return substitute(info(alias).type, subst);
    }
    if (auto* assoc = decl->as<AssociatedTypeDecl>()) {
        Type* owner = subst.thisType;
        if (owner == nullptr) owner = scopeOf(assoc)->selfType;  // inside the interface: This.Name
        if (owner == nullptr) return types.errorType();
        return normalize(types.associated(owner, assoc));
    }
    if (auto* param = decl->as<GenericTypeParamDecl>()) return substitute(types.genericParam(param), subst);
    return types.errorType();
}

Type* Checker::resolveType(Expr* expr) {
    Type* t = tryResolveType(expr);
    if (t) return t;
    // Say why it is not a type: an undeclared name, or something else.
    if (auto* name = expr->as<NameExpr>()) {
        Found f = lookupName(name->name.text());
        if (f.empty()) {
            if (!reportDerivativeRequest(*expr, name->name.text()))
                error(DiagCode::UndeclaredIdentifier, *expr, "undeclared identifier '" + std::string(name->name.text()) + "'");
        }
        else
            error(DiagCode::NotAType, *expr, "'" + std::string(name->name.text()) + "' is not a type");
    } else if (auto* app = expr->as<GenericAppExpr>(); app && app->base->is<NameExpr>() &&
               lookupName(app->base->as<NameExpr>()->name.text()).empty()) {
        std::string_view n = app->base->as<NameExpr>()->name.text();
        if (!reportDerivativeRequest(*app->base, n))
            error(DiagCode::UndeclaredIdentifier, *app->base, "undeclared identifier '" + std::string(n) + "'");
    } else if (expr->type == nullptr || !expr->type->isError()) {
        error(DiagCode::NotAType, *expr, "expression is not a type");
    }
    // Whatever lies below was not resolved either; it gets the error type so that no expression is untyped.
    typeSubtree(expr);
    expr->type = types.errorType();
    return expr->type;
}

void Checker::typeSubtree(Expr* root) {
    // Most type expressions are a single name (`float3`): nothing below it to type, nothing to remember.
    bool leaf = true;
    forEachChild(*root, [&](Node&) { leaf = false; });
    if (leaf) {
        if (root->type == nullptr) root->type = types.errorType();
        return;
    }
    std::vector<Node*> stack{root};
    while (!stack.empty()) {
        Node* node = stack.back();
        stack.pop_back();
        if (node != root && typedSubtrees.count(node)) continue;
        if (auto* e = node->as<Expr>(); e && e->type == nullptr) e->type = types.errorType();
        forEachChild(*node, [&](Node& child) { stack.push_back(&child); });
    }
    typedSubtrees.insert(root);
}

Type* Checker::tryResolveType(Expr* expr) {
    // Type expressions nest like expressions (`int[1][1]...`, `a.B.C...` are left-deep) and share their limit.
    if (exprDepth >= kMaxExprDepth) {
        reportExprDepth(*expr);
        typeSubtree(expr);
        return expr->type = types.errorType();
    }
    if (exprDepth == 0) exprDepthReported = false;
    ++exprDepth;
    Type* result = tryResolveTypeImpl(expr);
    --exprDepth;
    reportTypeDepth(*expr);
    if (result == nullptr) return nullptr;
    expr->type = result;
    // The name of an applied generic denotes the generic; it gets the applied type. Parts left unresolved
    // after an error (arguments past the count, a failed element) get the error type: no node stays untyped.
    if (auto* app = expr->as<GenericAppExpr>(); app && app->base->type == nullptr) app->base->type = result;
    typeSubtree(expr);
    return result;
}

Decl* Checker::namespaceNamed(Expr* expr) {
    if (auto* n = expr->as<NameExpr>()) {
        Found f = lookupName(n->name.text());
        return !f.decls.empty() && f.decls[0]->is<NamespaceDecl>() ? f.decls[0] : nullptr;
    }
    Expr* baseExpr = nullptr;
    Identifier member;
    if (auto* m = expr->as<MemberExpr>()) baseExpr = m->base, member = m->member;
    else if (auto* sm = expr->as<StaticMemberExpr>()) baseExpr = sm->base, member = sm->member;
    else return nullptr;
    Decl* outer = namespaceNamed(baseExpr);
    if (!outer) return nullptr;
    Found f = lookupMember(types.namespaceType(outer), member.text());
    return !f.decls.empty() && f.decls[0]->is<NamespaceDecl>() ? f.decls[0] : nullptr;
}

Type* Checker::tryResolveTypeImpl(Expr* expr) {
    Type* result = nullptr;
    switch (expr->kind) {
        case NodeKind::NameExpr: {
            auto* name = static_cast<NameExpr*>(expr);
            Found f = lookupName(name->name.text());
            if (f.builtinType) result = f.builtinType;
            for (Decl* d : f.decls)
                if (isTypeDecl(d)) {
                    resolved[expr] = d;
                    if (Type* defaulted = applyAllDefaults(d, *expr)) {
                        result = defaulted;
                        break;
                    }
                    result = typeOfTypeDecl(d, f.subst);
                    break;
                }
            break;
        }
        case NodeKind::ThisTypeExpr:
            for (Scope* s = scope; s && !result; s = s->parent) result = s->selfType;
            if (!result) result = types.errorType();
            break;
        case NodeKind::ErrorExpr: result = types.errorType(); break;
        case NodeKind::ParenExpr: result = tryResolveType(static_cast<ParenExpr*>(expr)->inner); break;
        case NodeKind::ArrayTypeExpr: {
            auto* arr = static_cast<ArrayTypeExpr*>(expr);
            Type* elem = resolveType(arr->element);
            IntVal count;
            if (arr->size && !evalInt(arr->size, count, true)) return expr->type = types.errorType();
            result = elem->isError() ? elem : types.array(elem, count);
            break;
        }
        case NodeKind::IndexExpr: {
            auto* idx = static_cast<IndexExpr*>(expr);
            Type* elem = tryResolveType(idx->base);
            if (!elem) return nullptr;
            IntVal count;
            if (idx->index && !evalInt(idx->index, count, true)) return expr->type = types.errorType();
            result = elem->isError() ? elem : types.array(elem, count);
            break;
        }
        case NodeKind::MemberExpr:
        case NodeKind::StaticMemberExpr: {
            Expr* baseExpr;
            Identifier member;
            if (auto* m = expr->as<MemberExpr>()) baseExpr = m->base, member = m->member;
            else baseExpr = static_cast<StaticMemberExpr*>(expr)->base, member = static_cast<StaticMemberExpr*>(expr)->member;
            Type* base = tryResolveType(baseExpr);
            if (!base) {
                // `ns.T`, `a::b::T`: a namespace is not a type but has member types.
                Decl* ns = namespaceNamed(baseExpr);
                if (!ns) return nullptr;
                base = types.namespaceType(ns);
            }
            if (base->isError()) return expr->type = base;
            Found f = lookupMember(base, member.text());
            for (Decl* d : f.decls) {
                if (!isTypeDecl(d)) continue;
                resolved[expr] = d;
                // Through a bound (M.Pattern, T.Assoc): the associated type of that very type.
                if (auto* assoc = d->as<AssociatedTypeDecl>()) result = normalize(types.associated(base, assoc));
                else result = typeOfTypeDecl(d, f.subst);
                break;
            }
            if (!result) {
                if (!f.decls.empty()) return nullptr;  // a value member: not a type
                if (base->kind == TypeKind::Namespace || base->kind == TypeKind::TypeOf) return nullptr;
                if (hasErrorBound(base)) return expr->type = types.errorType();
                if (base->kind == TypeKind::Resource && member.text() == "Handle") {
                    // `Texture2D.Handle` is Slang's `DescriptorHandle<Texture2D>`.
                    reportUnsupportedName(*expr, "DescriptorHandle");
                    return expr->type = types.errorType();
                }
                // `T.Name` on a type with no such member type: only report when the base is surely a type.
                error(base->kind == TypeKind::GenericParam || base->kind == TypeKind::Associated ? DiagCode::MemberNotInBound
                                                                                               : DiagCode::NoSuchMember,
                      SourceSpan{member.loc, uint32_t(member.text().size())},
                      "type '" + typeName(base) + "' has no member type '" + std::string(member.text()) + "'");
                result = types.errorType();
            }
            break;
        }
        case NodeKind::GenericAppExpr: {
            auto* app = static_cast<GenericAppExpr*>(expr);
            // `Box<int>`, or a generic of a namespace: `G::Box<int>`, `G.Box<int>`.
            std::string_view baseText;
            Found f;
            if (auto* baseName = app->base->as<NameExpr>()) {
                baseText = baseName->name.text();
                f = lookupName(baseText);
            } else {
                Expr* outer = nullptr;
                if (auto* m = app->base->as<MemberExpr>()) outer = m->base, baseText = m->member.text();
                else if (auto* sm = app->base->as<StaticMemberExpr>()) outer = sm->base, baseText = sm->member.text();
                Decl* ns = outer ? namespaceNamed(outer) : nullptr;
                if (!ns) return nullptr;
                f = lookupMember(types.namespaceType(ns), baseText);
                if (f.decls.empty()) return nullptr;  // no builtin generics inside namespaces
            }
            Decl* decl = nullptr;
            for (Decl* d : f.decls)
                if (isTypeDecl(d)) decl = d;
            if (decl == nullptr) {
                if (!f.decls.empty()) return nullptr;  // a generic function: `f<T>` is not a type
                ResourceKind rk{};
                BuiltinGeneric g = builtinGenericNamed(baseText, rk);
                if (g == BuiltinGeneric::None) return nullptr;
                size_t want = g == BuiltinGeneric::Vector ? 2 : g == BuiltinGeneric::Matrix ? 3 : 1;
                if (app->args.size() != want) {
                    error(DiagCode::GenericArgumentCount, *expr,
                          "'" + std::string(baseText) + "' takes " + std::to_string(want) +
                              " generic argument" + (want == 1 ? "" : "s") + ", not " + std::to_string(app->args.size()));
                    return expr->type = types.errorType();
                }
                Type* elem = resolveType(app->args[0]);
                if (elem->isError()) return expr->type = elem;
                if (g == BuiltinGeneric::Resource) {
                    // `RWTexture2D<unorm float4>`: float texels stored normalized (Slang's unorm / snorm).
                    TexelNorm norm = TexelNorm(app->normOf(0));
                    const bool texels = rk <= ResourceKind::RWTexture3D || rk == ResourceKind::Buffer ||
                                        rk == ResourceKind::RWBuffer || isCombinedSampler(rk);
                    const bool floats = (elem->kind == TypeKind::Scalar || elem->kind == TypeKind::Vector) &&
                                        elem->scalar == ScalarKind::Float;
                    if (norm != TexelNorm::None && (!texels || !floats)) {
                        error(DiagCode::TexelNormElement, *app->args[0],
                              std::string(norm == TexelNorm::Unorm ? "'unorm'" : "'snorm'") +
                                  " applies to the float or float-vector element of a texture or typed buffer, not to '" +
                                  typeName(elem) + "' of " + std::string(baseText));
                        return expr->type = types.errorType();
                    }
                    result = types.resource(rk, elem, norm);
                    break;
                }
                if (elem->kind == TypeKind::GenericParam || elem->kind == TypeKind::Associated) {
                    error(DiagCode::NotAvailableYet, *app->args[0],
                          "vectors and matrices whose element type is a generic parameter ('" + std::string(baseText) +
                              "<" + typeName(elem) + ", ...>') are not supported yet: use a scalar element type");
                    return expr->type = types.errorType();
                }
                if (elem->kind != TypeKind::Scalar) {
                    error(DiagCode::TypeMismatch, *app->args[0], "the element of a vector or matrix must be a scalar type, not '" + typeName(elem) + "'");
                    return expr->type = types.errorType();
                }
                IntVal dims[2];
                for (size_t i = 1; i < want; ++i)
                    if (!evalInt(app->args[i], dims[i - 1], true)) return expr->type = types.errorType();
                // A generic value parameter (`vector<float, N>`) stays symbolic until specialization.
                for (size_t i = 0; i + 1 < want; ++i)
                    if (!dims[i].isSymbolic() && (!dims[i].isConst() || dims[i].value < 1 || dims[i].value > 4)) {
                        error(DiagCode::NotConstant, *app->args[i + 1],
                              "a vector or matrix dimension must be a constant from 1 to 4 or a generic value parameter");
                        return expr->type = types.errorType();
                    }
                result = g == BuiltinGeneric::Vector ? types.vectorOf(elem->scalar, dims[0])
                                                     : types.matrixOf(elem->scalar, dims[0], dims[1]);
                break;
            }
            resolved[expr] = decl;
            std::vector<GenericArg> args;
            GenericParamList* generics = nullptr;
            if (auto* agg = decl->as<AggregateDecl>()) generics = agg->generics;
            if (auto* alias = decl->as<TypeAliasDecl>()) generics = alias->generics;
            for (uint32_t i = 0; i < app->args.size(); ++i) {
                if (generics && i >= generics->params.size()) {
                    args.push_back(GenericArg{});  // surplus: applyGeneric reports the count
                    continue;
                }
                bool wantValue = generics && i < generics->params.size() && generics->params[i]->is<GenericValueParamDecl>();
                args.push_back(resolveGenericArg(app->args[i], wantValue));
            }
            result = applyGeneric(decl, args, *expr);
            break;
        }
        default: return nullptr;
    }
    return result;
}

Type* Checker::applyAllDefaults(Decl* decl, const Node& at) {
    // `Measure m;` for `struct Measure<U = Unit5, let N : int = 2>`: every parameter takes its default, as
    // `Measure<>` would. Inside the struct itself (or an extension of it) the bare name is the struct's own type.
    auto* agg = decl->as<StructDecl>();
    if (!agg || !agg->generics || agg->generics->params.empty()) return nullptr;
    for (Decl* p : agg->generics->params) {
        auto* tp = p->as<GenericTypeParamDecl>();
        auto* vp = p->as<GenericValueParamDecl>();
        if ((tp && !tp->defaultType) || (vp && !vp->defaultValue)) return nullptr;
    }
    for (Scope* s = scope; s; s = s->parent)
        if (s->selfType && s->selfType->decl == decl) return nullptr;
    return applyGeneric(decl, {}, at);
}

GenericArg Checker::resolveGenericArg(Expr* expr, bool wantValue) {
    GenericArg arg;
    if (wantValue) {
        if (!evalInt(expr, arg.value, true)) arg.type = types.errorType();
    } else {
        arg.type = resolveType(expr);
    }
    return arg;
}

Substitution Checker::genericSubst(GenericParamList* generics, const std::vector<GenericArg>& args) {
    Substitution subst;
    if (generics == nullptr) return subst;
    for (uint32_t i = 0; i < generics->params.size() && i < args.size(); ++i) subst.map.push_back({generics->params[i], args[i]});
    return subst;
}

Type* Checker::applyGeneric(Decl* decl, const std::vector<GenericArg>& given, const Node& at) {
    GenericParamList* generics = nullptr;
    if (auto* agg = decl->as<AggregateDecl>()) generics = agg->generics;
    if (auto* alias = decl->as<TypeAliasDecl>()) generics = alias->generics;
    if (generics == nullptr || generics->params.empty()) {
        error(DiagCode::NotGeneric, at, "'" + std::string(decl->name.text()) + "' is not generic");
        return types.errorType();
    }
    std::vector<GenericArg> args = given;
    for (const GenericArg& a : args)
        if (a.type && a.type->isError()) return types.errorType();
    // Missing trailing arguments take their parameters' defaults.
    for (uint32_t i = uint32_t(args.size()); i < generics->params.size(); ++i) {
        Decl* p = generics->params[i];
        GenericArg def;
        if (auto* tp = p->as<GenericTypeParamDecl>(); tp && tp->defaultType) {
            ScopeGuard g(*this, scopeOf(tp));
            def.type = resolveType(tp->defaultType);
        } else if (auto* vp = p->as<GenericValueParamDecl>(); vp && vp->defaultValue) {
            ScopeGuard g(*this, scopeOf(vp));
            evalInt(vp->defaultValue, def.value, true);
        } else {
            break;
        }
        args.push_back(def);
    }
    if (args.size() != generics->params.size()) {
        error(DiagCode::GenericArgumentCount, at,
              "'" + std::string(decl->name.text()) + "' takes " + std::to_string(generics->params.size()) +
                  " generic arguments, not " + std::to_string(given.size()));
        return types.errorType();
    }
    Substitution subst = genericSubst(generics, args);
    if (!checkBounds(generics, subst, at)) return types.errorType();
    if (auto* alias = decl->as<TypeAliasDecl>()) {
        resolveHeader(alias);
        return substitute(info(alias).type, subst);
    }
    return types.declType(decl->is<InterfaceDecl>() ? TypeKind::Interface : TypeKind::Struct, decl, std::move(args));
}

bool Checker::checkBounds(GenericParamList* generics, const Substitution& subst, const Node& at) {
    auto check = [&](Type* arg, Type* bound, Decl* param) {
        if (bound->kind != TypeKind::Interface || arg == nullptr || arg->isError()) return true;
        if (conformsTo(arg, static_cast<InterfaceDecl*>(bound->decl)))
            return checkConformanceUnique(arg, static_cast<InterfaceDecl*>(bound->decl), at);
        if (auto* c = param->as<GenericConstraintDecl>()) {
            // `where S.Item : IPrice`: named by the clause (a constraint has no name of its own).
            error(DiagCode::BoundNotSatisfied, at,
                  "type '" + typeName(arg) + "' does not conform to '" + typeName(bound) + "', required by the where clause '" +
                      typeName(info(c).type) + " : " + typeName(bound) + "'")
                .note(c->span, "where clause declared here");
            return false;
        }
        error(DiagCode::BoundNotSatisfied, at,
              "type '" + typeName(arg) + "' does not conform to '" + typeName(bound) + "', required by generic parameter '" +
                  std::string(param->name.text()) + "'")
            .note(nameSpan(param), "generic parameter declared here");
        return false;
    };
    for (Decl* p : generics->params) {
        auto* tp = p->as<GenericTypeParamDecl>();
        if (!tp) continue;
        resolveHeader(tp);
        const GenericArg* arg = subst.find(tp);
        for (Type* bound : info(tp).bases)
            if (!check(arg ? arg->type : nullptr, bound, tp)) return false;
    }
    for (GenericConstraintDecl* c : generics->constraints) {
        resolveHeader(c);
        Type* subject = substitute(info(c).type, subst);
        for (Type* bound : info(c).bases)
            if (!check(subject, bound, c)) return false;
        if (Type* equal = info(c).equalType) {
            Type* want = substitute(equal, subst);
            if (subject->isError() || want->isError() || subject == want) continue;
            error(DiagCode::TypeEqualityNotSatisfied, at,
                  "the where clause '" + typeName(info(c).type) + " == " + typeName(equal) + "' is not satisfied: '" +
                      typeName(subject) + "' is not '" + typeName(want) + "'")
                .note(c->span, "where clause declared here");
            return false;
        }
    }
    return true;
}

namespace {

bool intExprOp(BinaryOp op, IntExpr::Op& out) {
    using O = IntExpr::Op;
    switch (op) {
        case BinaryOp::Add: out = O::Add; return true;
        case BinaryOp::Sub: out = O::Sub; return true;
        case BinaryOp::Mul: out = O::Mul; return true;
        case BinaryOp::Div: out = O::Div; return true;
        case BinaryOp::Mod: out = O::Mod; return true;
        case BinaryOp::Shl: out = O::Shl; return true;
        case BinaryOp::Shr: out = O::Shr; return true;
        case BinaryOp::BitAnd: out = O::BitAnd; return true;
        case BinaryOp::BitOr: out = O::BitOr; return true;
        case BinaryOp::BitXor: out = O::BitXor; return true;
        case BinaryOp::Less: out = O::Less; return true;
        case BinaryOp::LessEqual: out = O::LessEqual; return true;
        case BinaryOp::Greater: out = O::Greater; return true;
        case BinaryOp::GreaterEqual: out = O::GreaterEqual; return true;
        case BinaryOp::Equal: out = O::Equal; return true;
        case BinaryOp::NotEqual: out = O::NotEqual; return true;
        case BinaryOp::LogicalAnd: out = O::LogicalAnd; return true;
        case BinaryOp::LogicalOr: out = O::LogicalOr; return true;
        default: return false;
    }
}

}  // namespace

bool Checker::evalInt(Expr* expr, IntVal& out, bool diagnose) {
    auto fail = [&]() {
        if (expr->type == nullptr) checkExpr(expr);  // not a constant, but still a typed expression
        if (diagnose) error(DiagCode::NotConstant, *expr, "expression is not a compile-time integer constant");
        return false;
    };
    switch (expr->kind) {
        case NodeKind::IntLiteralExpr:
            expr->type = types.intType();
            out = IntVal::constant(int64_t(static_cast<IntLiteralExpr*>(expr)->value));
            return true;
        case NodeKind::ParenExpr: {
            bool ok = evalInt(static_cast<ParenExpr*>(expr)->inner, out, diagnose);
            expr->type = static_cast<ParenExpr*>(expr)->inner->type;
            return ok;
        }
        case NodeKind::ErrorExpr: expr->type = types.errorType(); return false;  // already diagnosed
        case NodeKind::NameExpr: {
            Found f = lookupName(static_cast<NameExpr*>(expr)->name.text());
            if (f.decls.empty()) {
                checkExpr(expr);  // diagnoses the undeclared name
                return false;
            }
            Decl* d = f.decls[0];
            resolved[expr] = d;
            if (auto* vp = d->as<GenericValueParamDecl>()) {
                expr->type = types.intType();
                out = IntVal::ofParam(vp);
                return true;
            }
            if (d->is<EnumCaseDecl>() || (d->is<VarDecl>() && (d->modifiers.has(ModifierKind::Const) || static_cast<VarDecl*>(d)->syntax == VarSyntax::Let))) {
                resolveHeader(d);
                expr->type = info(d).type;
                if (info(d).value.kind != IntVal::Kind::None) {
                    out = info(d).value;
                    return true;
                }
            }
            return fail();
        }
        case NodeKind::UnaryExpr: {
            auto* u = static_cast<UnaryExpr*>(expr);
            IntVal v;
            if (!evalInt(u->operand, v, diagnose)) {
                if (expr->type == nullptr) checkExpr(expr);
                return false;
            }
            expr->type = types.intType();
            if (u->op == UnaryOp::Plus) return out = v, true;
            const IntExpr::Op op = u->op == UnaryOp::Minus ? IntExpr::Op::Neg
                                   : u->op == UnaryOp::BitNot ? IntExpr::Op::BitNot
                                                              : IntExpr::Op::Not;
            if (u->op != UnaryOp::Minus && u->op != UnaryOp::BitNot && u->op != UnaryOp::Not) return fail();
            return types.intOp(op, v, {}, {}, out) || fail();  // Minus wraps
        }
        case NodeKind::BinaryExpr: {
            // A left-deep chain (`1 + 2 + 3 + ...`) is evaluated along its spine in a loop, as checkBinary
            // checks it, so its length costs no stack. Arithmetic wraps (64-bit two's complement).
            std::vector<BinaryExpr*> spine{static_cast<BinaryExpr*>(expr)};
            while (auto* inner = spine.back()->lhs->as<BinaryExpr>()) spine.push_back(inner);
            IntVal l;
            bool ok = evalInt(spine.back()->lhs, l, diagnose);
            for (size_t i = spine.size(); i-- > 0;) {
                BinaryExpr* b = spine[i];
                IntVal r;
                bool okR = evalInt(b->rhs, r, diagnose);
                if (!ok || !okR) {
                    ok = false;  // typed below, by checkExpr of the whole chain
                    continue;
                }
                b->type = types.intType();
                auto failHere = [&]() {
                    if (diagnose) error(DiagCode::NotConstant, *b, "expression is not a compile-time integer constant");
                    ok = false;
                };
                // Constants fold; an expression of generic value parameters (`N * 2`, `N * M`, `N / 2 + 1`)
                // stays symbolic until specialization (IntExprs.cpp).
                IntExpr::Op op;
                IntVal v;
                if (op = IntExpr::Op::Add; intExprOp(b->op, op) && op >= IntExpr::Op::Less) b->type = types.boolType();
                if (!intExprOp(b->op, op) || !types.intOp(op, l, r, {}, v)) {
                    failHere();
                    continue;
                }
                l = v;
            }
            if (!ok) {
                if (expr->type == nullptr) checkExpr(expr);  // typed, though not constant
                return false;
            }
            out = l;
            return true;
        }
        case NodeKind::ConditionalExpr: {
            // `N > 4 ? 2 : 1`: all three compile-time integers.
            auto* c = static_cast<ConditionalExpr*>(expr);
            IntVal cond, yes, no;
            const bool ok = evalInt(c->condition, cond, diagnose) & evalInt(c->thenExpr, yes, diagnose) &
                            evalInt(c->elseExpr, no, diagnose);
            if (!ok) {
                if (expr->type == nullptr) checkExpr(expr);
                return false;
            }
            expr->type = types.intType();
            return types.intOp(IntExpr::Op::Select, cond, yes, no, out) || fail();
        }
        case NodeKind::CastExpr:
        case NodeKind::CallExpr: {
            // `(int)N`, `int(N)`, `uint(N * 2)`: a compile-time integer converted to a 32- or 64-bit integer
            // type keeps its value (sizes and generic arguments are small); other conversions are not constants.
            Expr* typeExpr = nullptr;
            Expr* operand = nullptr;
            if (auto* cast = expr->as<CastExpr>()) typeExpr = cast->targetType, operand = cast->operand;
            else if (auto* call = expr->as<CallExpr>(); call->args.size() == 1) typeExpr = call->callee, operand = call->args[0];
            Type* target = typeExpr ? tryResolveType(typeExpr) : nullptr;
            const bool integer = target && target->kind == TypeKind::Scalar &&
                                 (target->scalar == ScalarKind::Int || target->scalar == ScalarKind::UInt ||
                                  target->scalar == ScalarKind::Int64 || target->scalar == ScalarKind::UInt64);
            if (!integer) return fail();
            if (expr->type == nullptr) checkExpr(expr);  // typed as any conversion is
            if (expr->type->isError()) return false;
            IntVal v;
            if (!evalInt(operand, v, false)) return fail();
            if (v.isConst() && target->scalar == ScalarKind::UInt) v.value = int64_t(uint32_t(v.value));
            if (v.isConst() && target->scalar == ScalarKind::Int) v.value = int64_t(int32_t(v.value));
            out = v;
            return true;
        }
        case NodeKind::MemberExpr:
        case NodeKind::StaticMemberExpr: {
            // `TileConfig::kHistory`, `Quality.High`: a static const member or an enum case, by member lookup.
            checkExpr(expr);
            Decl* d = expr->resolvedDecl;
            if (d && (d->is<EnumCaseDecl>() || (d->is<VarDecl>() && (d->modifiers.has(ModifierKind::Const) || static_cast<VarDecl*>(d)->syntax == VarSyntax::Let)))) {
                resolveHeader(d);
                if (info(d).value.kind != IntVal::Kind::None) {
                    out = info(d).value;
                    return true;
                }
            }
            if (expr->type && expr->type->isError()) return false;  // already diagnosed
            return fail();
        }
        default: return fail();
    }
}

}  // namespace facet::compiler::sema
