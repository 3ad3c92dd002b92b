// Declarations: their headers (a variable's type, a function's signature, an aggregate's bases, a generic
// parameter's bounds), resolved once and lazily in the declaration's own scope, and then their bodies.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

// Interfaces only, for bounds and interface inheritance; diagnoses anything else.
void keepInterfaces(Checker& c, ArenaSpan<Expr*> exprs, std::vector<Type*>& out, const char* what, bool allowStructs) {
    for (Expr* e : exprs) {
        Type* t = c.resolveType(e);
        if (t->isError()) {
            out.push_back(t);  // kept, so lookups through this bound stay silent instead of cascading
            continue;
        }
        if (t->kind == TypeKind::Interface || (allowStructs && t->kind == TypeKind::Struct)) {
            out.push_back(t);
            continue;
        }
        c.error(DiagCode::NotAnInterface, *e, "'" + typeName(t) + "' is not an interface and cannot be used as " + what);
    }
}

}  // namespace

void Checker::resolveHeader(Decl* decl) {
    DeclInfo& di = info(decl);
    if (di.state == DeclInfo::State::Resolved) return;
    if (di.state == DeclInfo::State::Resolving) {
        // A cycle (a typedef of itself, a static const initialised from itself): what is known so far stands.
        if (di.type == nullptr) di.type = types.errorType();
        return;
    }
    di.state = DeclInfo::State::Resolving;
    Scope* headerScope = scopeOf(decl);
    if (Scope* body = di.bodyScope) {
        // Aggregates resolve their bases outside their body but inside their generic parameters; callables
        // and generic typealiases resolve their signature inside their generic parameters.
        headerScope = decl->is<AggregateDecl>() ? body->parent : body;
    }
    ScopeGuard guard(*this, headerScope);
    switch (decl->kind) {
        case NodeKind::VarDecl:
        case NodeKind::ParamDecl: {
            auto* var = static_cast<VarDeclBase*>(decl);
            // A bit field's width (`uint flags : 4;`) is a constant.
            for (Semantic* sem : var->semantics)
                if (sem->bitWidth) {
                    IntVal width;
                    evalInt(sem->bitWidth, width, true);
                }
            if (var->typeExpr) di.type = resolveType(var->typeExpr);
            else if (var->init) di.type = checkExpr(var->init);
            else di.type = types.errorType();
            if (auto* v = decl->as<VarDecl>(); v && ((v->syntax == VarSyntax::Let && !v->init) ||
                                                     (v->syntax == VarSyntax::Var && !v->init && !v->typeExpr)))
                error(DiagCode::UntypedVariable, nameSpan(v),
                      v->syntax == VarSyntax::Let ? "'let " + std::string(v->name.text()) + "' needs an initial value: a let value cannot be assigned later"
                                                  : "'var " + std::string(v->name.text()) + "' needs a type or an initial value to take its type from");
            if (di.type->kind == TypeKind::Overloads || di.type->kind == TypeKind::TypeOf) di.type = types.errorType();
            di.type = shaderParameterType(var, di.type);  // an interface-typed shader parameter (SpecializationParams.cpp)
            // `static const int N = 4;` is a compile-time integer (array sizes, generic arguments).
            const bool immutable = var->modifiers.has(ModifierKind::Const) ||
                                   (decl->is<VarDecl>() && static_cast<VarDecl*>(decl)->syntax == VarSyntax::Let);
            if (var->init && immutable && di.type->kind == TypeKind::Scalar &&
                isIntegerScalar(di.type->scalar)) {
                IntVal v;
                if (evalInt(var->init, v, false)) di.value = v;
            }
            break;
        }
        case NodeKind::StructDecl:
        case NodeKind::InterfaceDecl:
        case NodeKind::ExtensionDecl: {
            auto* agg = static_cast<AggregateDecl*>(decl);
            bool isInterface = decl->is<InterfaceDecl>();
            keepInterfaces(*this, agg->bases, di.bases, isInterface ? "a base of an interface" : "a conformance",
                           decl->is<StructDecl>());
            // Slang structs inherit from one struct at most (any number of interfaces).
            if (decl->is<StructDecl>()) {
                uint32_t structBases = 0;
                for (size_t i = 0; i < di.bases.size() && i < agg->bases.size(); ++i)
                    if (di.bases[i]->kind == TypeKind::Struct && ++structBases == 2)
                        error(DiagCode::SeveralBaseStructs, *agg->bases[i],
                              "'" + std::string(decl->name.text()) + "' already inherits from a struct: a struct may inherit from one struct only");
            }
            if (!decl->is<ExtensionDecl>()) di.type = selfTypeOf(agg);
            else if (di.type == nullptr) di.type = types.errorType();
            if (agg->generics) {
                for (Decl* p : agg->generics->params) resolveHeader(p);
                for (Decl* c : agg->generics->constraints) resolveHeader(c);
            }
            break;
        }
        case NodeKind::EnumDecl: {
            auto* e = static_cast<EnumDecl*>(decl);
            di.type = selfTypeOf(e);
            // `enum class E : uint`: the underlying type must be an integer type or bool (Slang's rule).
            for (Expr* base : e->bases) {
                Type* u = resolveType(base);
                if (u->kind == TypeKind::Scalar && !isFloatScalar(u->scalar)) e->underlying = u;
                else if (!u->isError())
                    error(DiagCode::TypeMismatch, *base, "the underlying type of an enum must be an integer type or bool, not '" + typeName(u) + "'");
            }
            // Cases count up from the previous one (or from 0); each may set its own value.
            int64_t next = 0;
            for (Decl* m : e->members) {
                auto* c = m->as<EnumCaseDecl>();
                if (!c) continue;
                DeclInfo& ci = info(c);
                ci.state = DeclInfo::State::Resolved;
                ci.type = di.type;
                IntVal v = IntVal::constant(next);
                if (c->value) {
                    ScopeGuard inner(*this, info(e).bodyScope);
                    if (!evalInt(c->value, v, true) || !v.isConst()) v = IntVal::constant(next);
                }
                ci.value = v;
                next = v.value + 1;
            }
            break;
        }
        case NodeKind::EnumCaseDecl:
            if (decl->parent) resolveHeader(decl->parent);
            if (di.type == nullptr) di.type = types.intType();
            break;
        case NodeKind::TypeAliasDecl: {
            auto* alias = static_cast<TypeAliasDecl*>(decl);
            if (alias->generics) {
                for (Decl* p : alias->generics->params) resolveHeader(p);
                for (Decl* c : alias->generics->constraints) resolveHeader(c);
            }
            di.type = alias->aliased ? resolveType(alias->aliased) : types.errorType();
            if (di.type->kind == TypeKind::TypeOf) di.type = di.type->element;
            break;
        }
        case NodeKind::AssociatedTypeDecl: {
            auto* assoc = static_cast<AssociatedTypeDecl*>(decl);
            keepInterfaces(*this, assoc->bounds, di.bases, "the bound of an associated type", false);
            di.type = headerScope->selfType ? types.associated(headerScope->selfType, assoc) : types.errorType();
            break;
        }
        case NodeKind::GenericTypeParamDecl: {
            auto* param = static_cast<GenericTypeParamDecl*>(decl);
            di.type = types.genericParam(param);
            keepInterfaces(*this, param->bounds, di.bases, "a generic bound", false);
            if (param->defaultType) resolveType(param->defaultType);
            // `where T : IFoo` adds to T's bounds.
            if (GenericParamList* list = m_paramLists[param])
                for (GenericConstraintDecl* c : list->constraints) {
                    auto* subject = c->subject ? c->subject->as<NameExpr>() : nullptr;
                    if (!subject || subject->name.text() != param->name.text() || !c->bound || c->isEquality) continue;
                    ArenaSpan<Expr*> one(&c->bound, 1);
                    keepInterfaces(*this, one, di.bases, "a generic bound", false);
                }
            break;
        }
        case NodeKind::GenericValueParamDecl: {
            auto* param = static_cast<GenericValueParamDecl*>(decl);
            di.type = param->typeExpr ? resolveType(param->typeExpr) : types.intType();
            di.value = IntVal::ofParam(param);
            if (param->defaultValue) checkExprAs(param->defaultValue, di.type, "default generic argument");
            break;
        }
        case NodeKind::GenericConstraintDecl: {
            auto* c = static_cast<GenericConstraintDecl*>(decl);
            di.type = c->subject ? resolveType(c->subject) : types.errorType();
            if (c->isEquality) {
                // `where T.A == int`: what the subject stands for inside the generic (WhereClauses.cpp).
                Type* equal = c->bound ? resolveType(c->bound) : types.errorType();
                if (equal->kind == TypeKind::TypeOf) equal = equal->element;
                di.equalType = equal;
                if (!di.type->isError() && di.type->kind != TypeKind::Associated)
                    error(DiagCode::NotAvailableYet, *c->subject,
                          "a type-equality constraint on '" + typeName(di.type) +
                              "': only associated types of generic parameters can be constrained with '=='");
                break;
            }
            // A bound on a parameter of the same list was already taken by the parameter (and diagnosed there).
            bool onOwnParam = di.type->kind == TypeKind::GenericParam && m_paramLists[di.type->decl] == m_paramLists[c];
            if (c->bound && !onOwnParam) {
                ArenaSpan<Expr*> one(&c->bound, 1);
                keepInterfaces(*this, one, di.bases, "a generic bound", false);
            } else if (c->bound) {
                resolveHeader(di.type->decl);
                Type* b = c->bound->type ? c->bound->type : types.errorType();
                if (b->kind == TypeKind::Interface) di.bases.push_back(b);
            }
            break;
        }
        case NodeKind::PropertyDecl: {
            auto* prop = static_cast<PropertyDecl*>(decl);
            di.type = prop->typeExpr ? resolveType(prop->typeExpr) : types.errorType();
            break;
        }
        case NodeKind::AccessorDecl:
            // Typed by its property or subscript (checkAccessors); alone it has no type of its own.
            if (di.type == nullptr) di.type = types.voidType();
            break;
        case NodeKind::SubscriptDecl:
        case NodeKind::FuncDecl:
        case NodeKind::ConstructorDecl: {
            auto* fn = static_cast<CallableDecl*>(decl);
            if (fn->generics) {
                for (Decl* p : fn->generics->params) resolveHeader(p);
                for (Decl* c : fn->generics->constraints) resolveHeader(c);
            }
            if (auto* f = decl->as<FuncDecl>()) di.type = f->returnType ? resolveType(f->returnType) : types.voidType();
            else if (auto* sub = decl->as<SubscriptDecl>()) di.type = sub->returnType ? resolveType(sub->returnType) : types.errorType();
            else {
                Scope* s = headerScope;
                while (s && !s->selfType) s = s->parent;
                di.type = s ? s->selfType : types.errorType();
            }
            if (di.type->kind == TypeKind::TypeOf) di.type = di.type->element;
            for (ParamDecl* p : fn->params) {
                info(p).headerScope = headerScope;
                resolveHeader(p);
                di.paramTypes.push_back(info(p).type);
            }
            break;
        }
        default:
            if (di.type == nullptr) di.type = types.voidType();
            break;
    }
    di.state = DeclInfo::State::Resolved;
}

void Checker::checkVarDecl(VarDeclBase* var) {
    resolveHeader(var);
    DeclInfo& di = info(var);
    if (var->init && var->typeExpr) checkExprAs(var->init, di.type, "initializer");
    // `float a[] = {1, 2, 3}` takes its size from the initialiser.
    if (di.type->kind == TypeKind::Array && di.type->count.kind == IntVal::Kind::None) {
        if (auto* list = var->init ? var->init->as<InitListExpr>() : nullptr)
            di.type = types.array(di.type->element, IntVal::constant(list->elements.size()));
    }
}

void Checker::checkAttributes(ArenaSpan<Attribute*> attributes, const Decl* target) {
    for (Attribute* a : attributes) {
        if (checkAttributeUsage(a) || checkUserAttribute(a, target)) continue;
        for (Expr* arg : a->args) {
            auto* name = arg->as<NameExpr>();
            if (name && lookupName(name->name.text()).empty()) arg->type = types.errorType();
            else checkExpr(arg);
        }
    }
}

void Checker::checkDecl(Decl* decl) {
    if (info(decl).bodyChecked) return;
    info(decl).bodyChecked = true;
    checkAttributes(decl->attributes, decl);
    resolveHeader(decl);
    switch (decl->kind) {
        case NodeKind::VarDecl: {
            ScopeGuard guard(*this, scopeOf(decl));
            checkVarDecl(static_cast<VarDecl*>(decl));
            break;
        }
        case NodeKind::ModuleDecl:
        case NodeKind::NamespaceDecl:
        case NodeKind::CBufferDecl:
        case NodeKind::StructDecl:
        case NodeKind::InterfaceDecl:
        case NodeKind::ExtensionDecl:
        case NodeKind::EnumDecl:
            for (Decl* m : static_cast<ContainerDecl*>(decl)->members) checkDecl(m);
            break;
        case NodeKind::FuncDecl:
            if (static_cast<FuncDecl*>(decl)->isOperator) checkOperatorDecl(static_cast<FuncDecl*>(decl));
            checkCallableBody(static_cast<CallableDecl*>(decl));
            break;
        case NodeKind::ConstructorDecl: checkCallableBody(static_cast<CallableDecl*>(decl)); break;
        case NodeKind::PropertyDecl:
            checkAccessors(decl, static_cast<PropertyDecl*>(decl)->accessors, info(decl).type);
            break;
        case NodeKind::SubscriptDecl:
            checkAccessors(decl, static_cast<SubscriptDecl*>(decl)->accessors, info(decl).type);
            break;
        default: break;
    }
}

void Checker::checkAccessors(Decl* owner, ArenaSpan<AccessorDecl*> accessors, Type* valueType) {
    ScopeGuard guard(*this, scopeOf(owner));
    pushScope();
    if (auto* sub = owner->as<SubscriptDecl>())
        for (ParamDecl* p : sub->params) {
            declare(scope, p);
            if (p->init) checkExprAs(p->init, info(p).type, "default argument");
        }
    for (AccessorDecl* acc : accessors) {
        checkAttributes(acc->attributes);
        DeclInfo& ai = info(acc);
        ai.state = DeclInfo::State::Resolved;
        ai.type = acc->accessorKind == AccessorKind::Set ? types.voidType() : valueType;
        pushScope();
        for (ParamDecl* p : acc->params) {
            info(p).headerScope = scope;
            resolveHeader(p);
            declare(scope, p);
            if (p->init) checkExprAs(p->init, info(p).type, "default argument");
        }
        // `get` and `ref` take nothing; `set` takes the new value, of the property's (or element's) type.
        if (acc->accessorKind != AccessorKind::Set && !acc->params.empty())
            error(DiagCode::AccessorParameters, *acc->params[0], "a '" + std::string(acc->name.text()) + "' accessor takes no parameters");
        else if (acc->params.size() > 1)
            error(DiagCode::AccessorParameters, *acc->params[1], "a 'set' accessor takes one parameter, the new value");
        else if (acc->params.size() == 1 && info(acc->params[0]).type != valueType && !valueType->isError() &&
                 !info(acc->params[0]).type->isError())
            error(DiagCode::AccessorParameters, *acc->params[0],
                  "the parameter of 'set' must have the type '" + typeName(valueType) + "', not '" +
                      typeName(info(acc->params[0]).type) + "'");
        if (acc->accessorKind == AccessorKind::Set && acc->params.empty()) {
            // `set { flag = newValue; }`: the implicit parameter.
            ParamDecl* implicit = m_context.make<ParamDecl>();
            implicit->name = Identifier("newValue", acc->name.loc);
            implicit->span = acc->span;
            DeclInfo& ni = info(implicit);
            ni.state = DeclInfo::State::Resolved;
            ni.type = valueType;
            declare(scope, implicit);
            acc->implicitValue = implicit;  // lowering passes the assigned value as this parameter
        }
        if (acc->body) {
            CallableDecl* savedFn = currentFunction;
            Type* savedRet = currentReturnType;
            currentFunction = acc;
            currentReturnType = ai.type;
            checkStmt(acc->body);
            currentFunction = savedFn;
            currentReturnType = savedRet;
        }
        popScope();
    }
    popScope();
}

void Checker::checkCallableBody(CallableDecl* fn) {
    ScopeGuard guard(*this, info(fn).bodyScope ? info(fn).bodyScope : scopeOf(fn));
    pushScope();
    DeclInfo& di = info(fn);
    for (uint32_t i = 0; i < fn->params.size(); ++i) {
        ParamDecl* p = fn->params[i];
        declare(scope, p);
        checkAttributes(p->attributes, p);  // `[[vk::location(1)]] float3 position`
        if (p->init) checkExprAs(p->init, di.paramTypes[i], "default argument");
    }
    if (fn->body) {
        CallableDecl* savedFn = currentFunction;
        Type* savedRet = currentReturnType;
        uint32_t savedLoop = loopDepth, savedSwitch = switchDepth;
        std::vector<std::string_view> savedLabels = std::move(breakLabels);
        breakLabels.clear();
        currentFunction = fn;
        currentReturnType = fn->is<ConstructorDecl>() ? types.voidType() : di.type;
        loopDepth = switchDepth = 0;
        checkStmt(fn->body);
        checkReachesEnd(fn, currentReturnType);
        currentFunction = savedFn;
        currentReturnType = savedRet;
        loopDepth = savedLoop;
        switchDepth = savedSwitch;
        breakLabels = std::move(savedLabels);
    }
    popScope();
}

}  // namespace facet::compiler::sema
