// Calls: what the callee denotes (functions, methods through a value, a bound or an extension, intrinsics,
// resource methods, a type to construct), overload resolution by total conversion cost, inference of a
// generic function's type and value arguments from its arguments, and the check of their bounds.
#include <sstream>

#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string argList(const std::vector<Type*>& args) {
    std::string s = "(";
    for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + typeName(args[i]);
    return s + ")";
}

bool isTypeDecl(const Decl* d) {
    return d->is<StructDecl>() || d->is<InterfaceDecl>() || d->is<EnumDecl>() || d->is<TypeAliasDecl>() ||
           d->is<AssociatedTypeDecl>() || d->is<GenericTypeParamDecl>();
}

}  // namespace

Type* Checker::checkCall(CallExpr* expr) {
    if (isReinterpretCall(expr)) return checkReinterpret(expr);
    // The callee first, so diagnostics come in source order; its resolution needs no argument types.
    Callee callee = resolveCallee(expr->callee);
    if (callee.value) {
        // `f(args)` where `f` names a value: its type's `operator()` (Slang's function-call operator), called
        // as a method of the value (the callee is rewritten so that lowering sees a member call).
        Type* t = valueTypeOfDecl(callee.value, callee.subst, *expr->callee);
        if (t->kind == TypeKind::Struct && !lookupMember(t, "()").decls.empty()) {
            auto* member = m_context.make<MemberExpr>();
            member->span = expr->callee->span;
            member->base = expr->callee;
            member->member = Identifier("()", expr->callee->span.begin);
            expr->callee = member;
            callee = resolveCallee(member);
        } else {
            error(DiagCode::NotCallable, *expr->callee, quoted(callee.name) + " is not a function");
            callee = Callee{};
        }
    }
    if (expr->callee->type == nullptr)
        expr->callee->type = callee.kind == Callee::Kind::Error ? types.errorType() : types.overloads();
    std::vector<Type*> args;
    for (Expr* a : expr->args) args.push_back(checkValue(a));
    switch (callee.kind) {
        case Callee::Kind::Error: return types.errorType();
        case Callee::Kind::Functions: return callFunctions(expr, callee, args);
        case Callee::Kind::Intrinsic: return callIntrinsic(expr, callee, args);
        case Callee::Kind::Construct: return construct(expr, callee.type, args);
        case Callee::Kind::CoreMethod: return callCoreMethod(expr, callee, args);
        case Callee::Kind::ArrayCount: return callArrayCount(expr, callee.type);
        case Callee::Kind::ResourceMethod: {
            for (Type* a : args)
                if (a->isError()) return types.errorType();
            if (Type* typed = checkTypedByteAddressAccess(expr, callee, args)) return typed;
            if (callee.hasExplicitArgs) {
                error(DiagCode::NotAvailableYet, *expr->callee,
                      "explicit generic arguments on " + quoted(typeName(callee.type) + "." + std::string(callee.name)) +
                          " are not supported");
                return types.errorType();
            }
            std::vector<Type*> params;
            bool known = false;
            Type* result = resolveResourceMethod(types, callee.type, callee.name, args, params, known);
            if (!known) {
                error(DiagCode::NoSuchMember, *expr->callee, quoted(typeName(callee.type)) + " has no method " + quoted(callee.name));
                return types.errorType();
            }
            bool ok = result != nullptr;
            for (size_t i = 0; ok && i < params.size(); ++i) ok = convertible(args[i], params[i]);
            if (!ok) {
                error(DiagCode::NoMatchingOverload, *expr,
                      "no overload of " + quoted(typeName(callee.type) + "." + std::string(callee.name)) +
                          " takes the arguments " + argList(args));
                return types.errorType();
            }
            // The forms with a leading mip level (`GetDimensions(mip, w, h, levels)`, 3 arguments for a 1D
            // texture, 4 or 5 otherwise) read their first argument.
            bool mipForm = expr->args.size() >= 4 ||
                           (expr->args.size() == 3 && callee.type && callee.type->resource == ResourceKind::Texture1D);
            if (callee.name == "GetDimensions")
                for (size_t i = mipForm ? 1 : 0; i < expr->args.size(); ++i)
                    if (Expr* a = expr->args[i]; !isLValue(a)) error(DiagCode::NotAssignable, *a, "GetDimensions writes its arguments: they must be assignable variables");
            return result;
        }
    }
    return types.errorType();
}

Callee Checker::resolveCallee(Expr* expr) {
    Callee c;
    auto fromFound = [&](const Found& f, std::string_view name, Type* owner) {
        c.name = name;
        if (f.intrinsic && f.decls.empty()) {
            c.kind = Callee::Kind::Intrinsic;
            c.intrinsic = f.intrinsic;
            return;
        }
        if (f.builtinType && f.decls.empty()) {
            c.kind = Callee::Kind::Construct;
            c.type = f.builtinType;
            return;
        }
        for (Decl* d : f.decls)
            if (d->is<FuncDecl>() || d->is<ConstructorDecl>()) c.functions.push_back(d);
        if (!c.functions.empty()) {
            c.kind = Callee::Kind::Functions;
            c.subst = f.subst;
            return;
        }
        for (Decl* d : f.decls)
            if (isTypeDecl(d)) {
                c.kind = Callee::Kind::Construct;
                if (auto* assoc = d->as<AssociatedTypeDecl>(); assoc && owner) c.type = normalize(types.associated(owner, assoc));
                else c.type = typeOfTypeDecl(d, f.subst);
                return;
            }
        if (!f.decls.empty() && f.decls[0]->is<VarDeclBase>() && expr->is<NameExpr>()) {
            c.value = f.decls[0];  // a value called: checkCall looks for its `operator()`
            c.subst = f.subst;
            return;
        }
        error(DiagCode::NotCallable, *expr, quoted(name) + " is not a function");
    };
    switch (expr->kind) {
        case NodeKind::ParenExpr: return resolveCallee(static_cast<ParenExpr*>(expr)->inner);
        case NodeKind::NameExpr: {
            auto* n = static_cast<NameExpr*>(expr);
            Found f = lookupName(n->name.text());
            expr->type = types.overloads();
            if (f.empty()) {
                if (!reportDerivativeRequest(*expr, n->name.text()))
                    error(DiagCode::UndeclaredIdentifier, *expr, "undeclared identifier " + quoted(n->name.text()));
                expr->type = types.errorType();
                return c;
            }
            if (!f.decls.empty()) resolved[expr] = f.decls[0];
            fromFound(f, n->name.text(), nullptr);
            return c;
        }
        case NodeKind::GenericAppExpr: {
            auto* app = static_cast<GenericAppExpr*>(expr);
            if (Type* t = tryResolveType(expr)) {
                c.kind = t->isError() ? Callee::Kind::Error : Callee::Kind::Construct;
                c.type = t;
                return c;
            }
            c = resolveCallee(app->base);
            if (app->base->type == nullptr) app->base->type = c.kind == Callee::Kind::Error ? types.errorType() : types.overloads();
            c.hasExplicitArgs = true;
            for (Expr* a : app->args) {
                GenericArg arg;
                if (Type* t = tryResolveType(a)) arg.type = t;
                else if (!evalInt(a, arg.value, true)) arg.type = types.errorType();
                c.explicitArgs.push_back(arg);
            }
            expr->type = types.overloads();
            return c;
        }
        case NodeKind::MemberExpr:
        case NodeKind::StaticMemberExpr: {
            Expr* baseExpr;
            Identifier member;
            if (auto* m = expr->as<MemberExpr>()) baseExpr = m->base, member = m->member;
            else baseExpr = static_cast<StaticMemberExpr*>(expr)->base, member = static_cast<StaticMemberExpr*>(expr)->member;
            Type* base = checkExpr(baseExpr);
            if (base->isError()) {
                expr->type = base;
                return c;
            }
            Type* owner = base->kind == TypeKind::TypeOf ? base->element : base;
            while (owner->kind == TypeKind::Resource && isBlockResource(owner->resource) && owner->element) owner = owner->element;
            if (owner->kind == TypeKind::Array && base->kind != TypeKind::TypeOf && member.text() == "getCount") {
                // Slang's `arr.getCount()`: the array's element count (its core module's Array<T, N> method).
                c.kind = Callee::Kind::ArrayCount;
                c.type = owner;
                c.name = member.text();
                expr->type = types.overloads();
                return c;
            }
            if (owner->kind == TypeKind::Resource) {
                c.kind = Callee::Kind::ResourceMethod;
                c.type = owner;
                c.name = member.text();
                expr->type = types.overloads();
                return c;
            }
            Found f = lookupMember(owner, member.text());
            if (f.decls.empty() && base->kind != TypeKind::TypeOf && coreMethodCallee(owner, member.text(), c)) {
                expr->type = types.overloads();  // `a.add(b)`: a core interface's requirement
                return c;
            }
            if (f.decls.empty()) {
                expr->type = memberType(base, member, *expr);  // diagnoses the missing member
                return c;
            }
            resolved[expr] = f.decls[0];
            expr->type = types.overloads();
            fromFound(f, member.text(), owner);
            // `Type.method()` needs a static method; an instance method needs a value to call it on.
            if (c.kind == Callee::Kind::Functions && base->kind == TypeKind::TypeOf) {
                bool anyStatic = false;
                for (Decl* d : c.functions)
                    if (d->modifiers.has(ModifierKind::Static) || d->is<ConstructorDecl>()) anyStatic = true;
                if (!anyStatic) {
                    error(DiagCode::InstanceMemberWithoutValue, *expr,
                          quoted(member.text()) + " is not static: call it on a value of type " +
                              quoted(typeName(owner)) + ", not on the type");
                    c = Callee{};
                }
            }
            return c;
        }
        default: {
            Type* t = checkExpr(expr);
            if (t->isError()) return c;
            if (t->kind == TypeKind::TypeOf) {
                c.kind = Callee::Kind::Construct;
                c.type = t->element;
                return c;
            }
            error(DiagCode::NotCallable, *expr, "a value of type " + quoted(typeName(t)) + " cannot be called");
            return c;
        }
    }
}

bool Checker::unify(Type* param, Type* arg, GenericParamList* generics, Substitution& subst) {
    if (param == nullptr || arg == nullptr) return true;
    auto owns = [&](const Decl* d) {
        for (Decl* p : generics->params)
            if (p == d) return true;
        return false;
    };
    switch (param->kind) {
        case TypeKind::GenericParam:
            if (owns(param->decl) && !subst.find(param->decl)) {
                GenericArg a;
                a.type = arg;
                // A block argument for a parameter bounded by interfaces stands for its element (the block
                // converts to it): `shade(material)` with a ParameterBlock<M> material infers M. No block
                // type conforms to an interface, so this never hides a valid inference.
                if (arg->kind == TypeKind::Resource && isBlockResource(arg->resource) && arg->element)
                    if (auto* tp = param->decl->as<GenericTypeParamDecl>()) {
                        resolveHeader(tp);
                        if (!info(tp).bases.empty()) a.type = arg->element;
                    }
                subst.map.push_back({param->decl, a});
            }
            return true;
        case TypeKind::Array:
            if (arg->kind != TypeKind::Array) return true;
            if (param->count.isPlainParam() && owns(param->count.param) && !subst.find(param->count.param)) {
                GenericArg a;
                a.value = arg->count;
                subst.map.push_back({param->count.param, a});
            }
            return unify(param->element, arg->element, generics, subst);
        case TypeKind::Vector:
        case TypeKind::Matrix: {
            // `vector<float, N>` against float3 infers N = 3 (and R, C from a matrix).
            // A symbolic argument (`vector<int, M>` inside another generic) binds N = M.
            if (arg->kind != param->kind) return true;
            auto bind = [&](const IntVal& dim, const IntVal& value) {
                if (!dim.isPlainParam() || !owns(dim.param) || subst.find(dim.param)) return;
                GenericArg a;
                a.value = value;
                subst.map.push_back({dim.param, a});
            };
            bind(param->symCols, arg->symCols.isSymbolic() ? arg->symCols : IntVal::constant(arg->cols));
            if (param->kind == TypeKind::Matrix)
                bind(param->symRows, arg->symRows.isSymbolic() ? arg->symRows : IntVal::constant(arg->rows));
            return true;
        }
        case TypeKind::Resource:
            return arg->kind == TypeKind::Resource ? unify(param->element, arg->element, generics, subst) : true;
        case TypeKind::Struct:
            if (arg->kind != TypeKind::Struct || arg->decl != param->decl) return true;
            for (size_t i = 0; i < param->args.size() && i < arg->args.size(); ++i) {
                const GenericArg& p = param->args[i];
                if (p.type) unify(p.type, arg->args[i].type, generics, subst);
                else if (p.value.isPlainParam() && owns(p.value.param) && !subst.find(p.value.param)) {
                    GenericArg a;
                    a.value = arg->args[i].value;
                    subst.map.push_back({p.value.param, a});
                }
            }
            return true;
        default: return true;
    }
}

Type* Checker::callFunctions(CallExpr* expr, Callee& callee, const std::vector<Type*>& args) {
    for (Type* a : args) {
        if (a->isError()) return types.errorType();
        if (a->kind == TypeKind::Struct) resolveHeader(a->decl);  // its base struct, for the conversion to it
    }
    struct Failure {
        CallableDecl* fn;
        enum { Arity, Conversion, Infer, Bound } why;
    };
    CallableDecl* best = nullptr;
    CallableDecl* ambiguous = nullptr;  // a candidate as good as best
    Substitution bestSubst;
    int bestCost = kNoConversion;
    std::vector<std::pair<CallableDecl*, Substitution>> viable;  // the cheapest candidates so far
    std::vector<Failure> failures;
    for (Decl* d : callee.functions) {
        auto* fn = static_cast<CallableDecl*>(d);
        resolveHeader(fn);
        const DeclInfo& fi = info(fn);
        uint32_t required = 0;
        for (ParamDecl* p : fn->params)
            if (!p->init) ++required;
        if (args.size() < required || args.size() > fn->params.size()) {
            failures.push_back({fn, Failure::Arity});
            continue;
        }
        Substitution s = callee.subst;
        bool inferFailed = false, boundFailed = false;
        if (fn->generics && !fn->generics->params.empty()) {
            for (size_t i = 0; i < callee.explicitArgs.size() && i < fn->generics->params.size(); ++i)
                s.map.push_back({fn->generics->params[i], callee.explicitArgs[i]});
            for (size_t i = 0; i < args.size(); ++i) unify(fi.paramTypes[i], args[i], fn->generics, s);
            // A parameter neither given nor inferred takes its default (`U : IUnit = Unit5`).
            for (Decl* p : fn->generics->params) {
                if (s.find(p)) continue;
                GenericArg def;
                if (auto* tp = p->as<GenericTypeParamDecl>(); tp && tp->defaultType) {
                    ScopeGuard g(*this, scopeOf(tp));
                    def.type = substitute(resolveType(tp->defaultType), s);
                } else if (auto* vp = p->as<GenericValueParamDecl>(); vp && vp->defaultValue) {
                    ScopeGuard g(*this, scopeOf(vp));
                    if (!evalInt(vp->defaultValue, def.value, true)) def.type = types.errorType();
                } else {
                    inferFailed = true;
                    continue;
                }
                s.map.push_back({p, def});
            }
            // Bounds, where clauses (on associated types too) and type equalities.
            if (!inferFailed && !boundsHold(fn->generics, s)) boundFailed = true;
        }
        if (inferFailed || boundFailed) {
            failures.push_back({fn, inferFailed ? Failure::Infer : Failure::Bound});
            continue;
        }
        int cost = 0;
        for (size_t i = 0; i < args.size() && cost < kNoConversion; ++i)
            cost += valueConversionCost(args[i], substitute(fi.paramTypes[i], s));
        if (cost >= kNoConversion) {
            failures.push_back({fn, Failure::Conversion});
            continue;
        }
        if (cost < bestCost) {
            bestCost = cost;
            viable.clear();
        }
        if (cost == bestCost) viable.push_back({fn, s});
    }
    // Among the cheapest, those no other candidate ranks above (Slang's order: a concrete member before a
    // requirement, a type's own member before an extension's, a non-generic extension's before a generic
    // one's, fewer generic parameters before more); a definition and its prototype are one candidate.
    for (size_t i = 0; i < viable.size(); ++i) {
        bool beaten = false;
        for (size_t j = 0; j < viable.size() && !beaten; ++j)
            beaten = j != i && compareCandidates(viable[j].first, viable[i].first) < 0;
        if (beaten) continue;
        if (best == nullptr) {
            best = viable[i].first;
            bestSubst = viable[i].second;
        } else if (best == viable[i].first) {
            continue;  // found twice (a file included twice, a name seen through two paths)
        } else if (info(best).paramTypes == info(viable[i].first).paramTypes &&
                   (best->parent == viable[i].first->parent ||
                    !(best->parent && best->parent->is<ExtensionDecl>()) && !(viable[i].first->parent && viable[i].first->parent->is<ExtensionDecl>())) &&
                   (best->generics == nullptr) == (viable[i].first->generics == nullptr)) {
            if (!best->body && viable[i].first->body) {
                best = viable[i].first;
                bestSubst = viable[i].second;
            }
        } else if (ambiguous == nullptr) {
            ambiguous = viable[i].first;
        }
    }
    if (best && ambiguous) {
        std::string name(best->name.text());
        error(DiagCode::AmbiguousCall, *expr, "the call of " + quoted(name) + " with " + argList(args) + " is ambiguous")
            .note(nameSpan(best), "candidate " + quoted(name) + argList(info(best).paramTypes))
            .note(nameSpan(ambiguous), "candidate " + quoted(name) + argList(info(ambiguous).paramTypes));
        return types.errorType();
    }
    std::string name = callee.functions.empty() ? "" : std::string(callee.functions[0]->name.text());
    if (best == nullptr) {
        if (failures.size() == 1 && failures[0].why == Failure::Infer) {
            error(DiagCode::CannotInferGeneric, *expr,
                  "cannot infer the generic arguments of " + quoted(name) + " from the arguments " + argList(args))
                .note(nameSpan(failures[0].fn), "declared here");
        } else if (failures.size() == 1 && failures[0].why == Failure::Bound) {
            Substitution s = callee.subst;
            CallableDecl* fn = failures[0].fn;
            for (size_t i = 0; i < callee.explicitArgs.size() && i < fn->generics->params.size(); ++i)
                s.map.push_back({fn->generics->params[i], callee.explicitArgs[i]});
            for (size_t i = 0; i < args.size(); ++i) unify(info(fn).paramTypes[i], args[i], fn->generics, s);
            checkBounds(fn->generics, s, *expr);
        } else {
            Diagnostic& d = error(DiagCode::NoMatchingOverload, *expr,
                                  "no overload of " + quoted(name) + " takes the arguments " + argList(args));
            for (size_t i = 0; i < failures.size() && i < 4; ++i) {
                std::vector<Type*> params = info(failures[i].fn).paramTypes;
                d.note(nameSpan(failures[i].fn), "candidate " + quoted(name) + argList(params));
            }
        }
        return types.errorType();
    }
    resolved[expr] = best;
    // A bound met through two equally specific extensions is ambiguous (E0411).
    if (best->generics && !m_blanketExtensions.empty() && !checkBounds(best->generics, bestSubst, *expr)) return types.errorType();
    if (best->generics && !best->generics->params.empty()) {
        std::vector<GenericArg>& recorded = callGenericArgs[expr];
        for (Decl* p : best->generics->params)
            if (const GenericArg* a = bestSubst.find(p)) recorded.push_back(*a);
    }
    checkOutArguments(expr, best);
    if (best->is<ConstructorDecl>()) return callee.subst.thisType ? callee.subst.thisType : info(best).type;
    return substitute(info(best).type, bestSubst);
}

int Checker::compareCandidates(CallableDecl* a, CallableDecl* b) {
    auto isRequirement = [](const CallableDecl* d) { return d->parent && d->parent->is<InterfaceDecl>(); };
    if (isRequirement(a) != isRequirement(b)) return isRequirement(a) ? 1 : -1;
    auto* extA = a->parent ? a->parent->as<ExtensionDecl>() : nullptr;
    auto* extB = b->parent ? b->parent->as<ExtensionDecl>() : nullptr;
    if ((extA != nullptr) != (extB != nullptr)) return extA ? 1 : -1;
    if (extA && extB) {
        bool genericA = extA->generics && !extA->generics->params.empty();
        bool genericB = extB->generics && !extB->generics->params.empty();
        if (genericA != genericB) return genericA ? 1 : -1;
    }
    size_t countA = a->generics ? a->generics->params.size() : 0;
    size_t countB = b->generics ? b->generics->params.size() : 0;
    if (countA != countB) return countA < countB ? -1 : 1;
    return 0;
}

void Checker::checkOutArguments(CallExpr* expr, CallableDecl* fn) {
    for (uint32_t i = 0; i < expr->args.size() && i < fn->params.size(); ++i) {
        const ModifierSet& m = fn->params[i]->modifiers;
        if ((m.has(ModifierKind::Out) || m.has(ModifierKind::InOut)) && !isLValue(expr->args[i]))
            reportNotAssignable(expr->args[i], "argument " + std::to_string(i + 1) + " of " + quoted(fn->name.text()) +
                                                   " is an out parameter: it must be an assignable variable");
    }
}

Type* Checker::callIntrinsic(CallExpr* expr, const Callee& callee, const std::vector<Type*>& args) {
    std::vector<Type*> params;
    Type* result = genericIntrinsic(*callee.intrinsic, args);  // `sin(x)` with x : T : __BuiltinFloatingPointType
    if (!result) result = resolveIntrinsic(types, *callee.intrinsic, args, params);
    bool ok = result != nullptr;
    for (size_t i = 0; ok && i < params.size(); ++i) ok = convertible(args[i], params[i]);
    if (!ok) {
        error(DiagCode::NoMatchingOverload, *expr,
              "no overload of intrinsic " + quoted(callee.name) + " takes the arguments " + argList(args));
        return types.errorType();
    }
    callIntrinsics[expr] = callee.intrinsic;
    IntrinsicPattern p = callee.intrinsic->pattern;
    if (p == IntrinsicPattern::Interlocked || p == IntrinsicPattern::Interlocked3) {
        if (!isLValue(expr->args[0]))
            error(DiagCode::NotAssignable, *expr->args[0], "the destination of " + quoted(callee.name) + " must be an assignable variable");
        if (args.size() == (p == IntrinsicPattern::Interlocked ? 3u : 4u) && !isLValue(expr->args.back()))
            error(DiagCode::NotAssignable, *expr->args.back(), "the original-value output of " + quoted(callee.name) + " must be an assignable variable");
    }
    return result;
}

Type* Checker::construct(CallExpr* expr, Type* type, const std::vector<Type*>& args) {
    for (Type* a : args)
        if (a->isError()) return type;
    auto bad = [&](const std::string& why) {
        error(DiagCode::InvalidConstructor, *expr, "cannot construct " + quoted(typeName(type)) + " from " + argList(args) + ": " + why);
        return types.errorType();
    };
    switch (type->kind) {
        case TypeKind::Error: return type;
        case TypeKind::Scalar:
            if (args.size() == 1 && genericConvertible(args[0], type)) return type;  // `float(t)`, t : __BuiltinArithmeticType
            if (args.size() != 1 || !(args[0]->isNumericShape() || args[0]->kind == TypeKind::Enum)) return bad("expected one numeric value");
            return type;
        case TypeKind::Enum:
            // `E(x)`: an enum from one integer, bool or enum value (Slang's explicit enum conversion).
            if (args.size() != 1 || !(args[0]->kind == TypeKind::Enum ||
                                      (args[0]->kind == TypeKind::Scalar && !isFloatScalar(args[0]->scalar))))
                return bad("expected one integer value");
            return type;
        case TypeKind::Vector:
        case TypeKind::Matrix: {
            uint32_t want = elementCount(type), have = 0;
            for (Type* a : args) {
                if (!a->isNumericShape() || (type->kind == TypeKind::Vector && a->kind == TypeKind::Matrix)) return bad("arguments must be scalars or vectors");
                have += elementCount(a);
            }
            if (have == want || (args.size() == 1 && args[0]->kind == TypeKind::Scalar)) return type;
            return bad("expected " + std::to_string(want) + " elements, got " + std::to_string(have));
        }
        case TypeKind::Struct: return constructStruct(expr, type, args);
        case TypeKind::GenericParam:
        case TypeKind::Associated:
        case TypeKind::This: {
            // `T(1)` with T : IArithmetic (the core module's `__init(int)` and its builtin conversions).
            if (args.size() == 1 && (args[0] == type || genericConvertible(args[0], type))) return type;
            // Constructors a bound requires (`__init` in an interface).
            Callee ctor;
            ctor.kind = Callee::Kind::Functions;
            std::vector<InterfaceDecl*> ifaces;
            conformances(type, ifaces);
            for (InterfaceDecl* i : ifaces)
                for (Decl* m : i->members)
                    if (m->is<ConstructorDecl>()) ctor.functions.push_back(m);
            if (ctor.functions.empty()) return args.empty() ? type : bad("its bounds declare no constructor");
            ctor.subst.thisType = type;
            Type* t = callFunctions(expr, ctor, args);
            return t->isError() ? t : type;
        }
        default: return bad("it has no constructors");
    }
}

Type* Checker::callArrayCount(CallExpr* expr, Type* array) {
    if (!expr->args.empty()) {
        error(DiagCode::NoMatchingOverload, *expr, "getCount() of an array takes no arguments");
        return types.errorType();
    }
    const IntVal& count = array->count;
    if (count.kind == IntVal::Kind::None) {
        error(DiagCode::NotAvailableYet, *expr,
              "getCount() of an unsized array is not supported yet: its length is known only at run time");
        return types.errorType();
    }
    return types.intType();
}

}  // namespace facet::compiler::sema
