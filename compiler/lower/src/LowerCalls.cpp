// Lowering of calls: intrinsics, resource methods, constructions, direct calls (member functions with their
// `this` first and the owner's generic arguments before the callee's own) and calls through an interface
// bound (WitnessCall, resolved by specialization).
#include "LowererImpl.h"

#include "facet/compiler/sema/CoreMethods.h"

namespace facet::compiler::lower {

namespace {

bool isSymbolicType(const Type* t) {
    return t && (t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This ||
                 t->hasSymbolicDims());
}

Expr* stripParens(Expr* e) {
    while (auto* p = e->as<ParenExpr>()) e = p->inner;
    return e;
}

Type* stripTypeOf(Type* t) { return t && t->kind == TypeKind::TypeOf ? t->element : t; }

bool isBlock(const Type* t) { return t && t->kind == TypeKind::Resource && sema::isBlockResource(t->resource) && t->element; }

bool isByReference(const ir::Param& p) { return p.direction != ir::ParamDirection::In; }

}  // namespace

ir::Expr* Lowerer::lowerCall(CallExpr* call) {
    if (sema::CoreMethod method = m_checker.coreMethod(call); method != sema::CoreMethod::None)
        return lowerCoreMethod(call, method);
    if (Expr* expansion = m_checker.reinterpretExpansion(call)) return lowerInit(expansion, call->type);
    std::vector<ir::Expr*> args;
    for (Expr* a : call->args) args.push_back(lowerExpr(a));
    std::vector<Type*> argTypes;
    for (ir::Expr* a : args) argTypes.push_back(a->type);
    Expr* callee = stripParens(call->callee);

    if (const sema::Intrinsic* intrinsic = m_checker.resolvedIntrinsic(call)) {
        std::vector<Type*> paramTypes;
        sema::resolveIntrinsic(m_types, *intrinsic, argTypes, paramTypes);
        ir::Expr* e = newExpr(ExprOp::Intrinsic, call->type, *call);
        e->name = intrinsic->name;
        for (size_t i = 0; i < args.size(); ++i) {
            // Atomics' destination and `out original` are references: never converted.
            const bool reference = (intrinsic->pattern == sema::IntrinsicPattern::Interlocked ||
                                    intrinsic->pattern == sema::IntrinsicPattern::Interlocked3) &&
                                   (i == 0 || (i + 1 == args.size() && args.size() > (intrinsic->pattern == sema::IntrinsicPattern::Interlocked ? 2u : 3u)));
            e->operands.push_back(reference || i >= paramTypes.size() ? args[i] : coerce(args[i], paramTypes[i]));
        }
        return e;
    }

    Decl* decl = m_checker.resolvedDecl(call);
    // `j.rate<Low>(l)`: the explicit arguments are the checker's (genericArguments); the value is j.
    Expr* named = callee;
    if (auto* app = named->as<GenericAppExpr>()) named = stripParens(app->base);
    auto* memberCallee = named->as<MemberExpr>();
    auto* staticCallee = named->as<StaticMemberExpr>();
    Expr* baseExpr = memberCallee ? memberCallee->base : staticCallee ? staticCallee->base : nullptr;

    // `arr.getCount()`: the array type's element count (a constant, or an expression of generic value
    // parameters that specialization folds).
    if (!decl && memberCallee && baseExpr->type && baseExpr->type->kind == TypeKind::Array &&
        memberCallee->member.text() == "getCount")
        return lowerIntVal(baseExpr->type->count, call->type, call->span.begin);

    if (!decl && baseExpr) {
        if (Type* t = typedByteAddressType(call, "Load")) return lowerTypedByteAddressLoad(call, t);
        if (typedByteAddressType(call, "Store"))
            return unsupported(*call, "a typed byte-address Store<T> inside an expression (write it as a statement)", call->type);
    }

    // Resource methods: `tex.Sample(s, uv)`, `buffer.Load(i)`, `tex.GetDimensions(w, h)`.
    if (!decl && baseExpr && baseExpr->type && baseExpr->type->kind == TypeKind::Resource && !isBlock(baseExpr->type)) {
        ir::Expr* resource = lowerExpr(baseExpr);
        std::vector<Type*> paramTypes;
        bool known = false;
        std::string_view method = memberCallee ? memberCallee->member.text() : staticCallee->member.text();
        sema::resolveResourceMethod(m_types, resource->type, method, argTypes, paramTypes, known);
        ir::Expr* e = newExpr(ExprOp::ResourceCall, call->type, *call);
        e->name = method;
        e->operands.push_back(resource);
        for (size_t i = 0; i < args.size(); ++i)
            e->operands.push_back(i < paramTypes.size() && method != "GetDimensions" ? coerce(args[i], paramTypes[i]) : args[i]);
        return e;
    }

    // A struct without constructors built member by member (`S(a, b)`, `S()`), or `S(s)`, a copy (a cast).
    if ((!decl || decl->is<StructDecl>() || decl->is<TypeAliasDecl>()) && structOf(call->type) &&
        (!callee->type || callee->type->kind == TypeKind::TypeOf || callee->type->kind == TypeKind::Overloads ||
         stripTypeOf(callee->type) == call->type)) {
        if (args.size() == 1 && args[0]->type == call->type) return args[0];
        if (args.size() == 1 && structOf(args[0]->type))
            if (ir::Expr* base = upcast(args[0], structOf(call->type))) return base;
        return memberwise(call->type, args.size(), [&](size_t i, Type* slot) { return coerce(args[i], slot); }, call->span.begin);
    }
    // Construction of a builtin type: `float3(v.xy, 1)`, `float4(0)`, `int(x)`.
    if (!decl || (!decl->is<FuncDecl>() && !decl->is<ConstructorDecl>())) {
        Type* type = call->type;
        // The checker leaves the callee of a construction typed as the type itself (or its TypeOf).
        const bool namesType = !callee->type || stripTypeOf(callee->type) == type || callee->type->kind == TypeKind::TypeOf ||
                               callee->type->kind == TypeKind::Overloads;
        // `E(x)`: an enum from one integer (the checker allows nothing else).
        if (type && namesType && type->kind == TypeKind::Enum && args.size() == 1) return coerce(args[0], type);
        // `T(x)` on a generic T (the core interfaces' conversion): one argument, converted.
        if (type && namesType && args.size() == 1 && (isSymbolicType(type) || isSymbolicType(args[0]->type)))
            return coerce(args[0], type);
        // `T()` with T : IDefaultInitializable: the default of whatever type T becomes.
        if (type && namesType && args.empty() && isTypeParameter(type) && m_checker.isDefaultInitializable(type))
            return genericDefault(type, call->span.begin);
        if (!type || !namesType || !type->isNumericShape())
            return unsupported(*call, "this call", call->type);
        if (args.size() == 1 && (args[0]->type->kind == TypeKind::Scalar || args[0]->type->sameShape(type))) return coerce(args[0], type);
        ir::Expr* e = newExpr(ExprOp::Construct, type, *call);
        for (ir::Expr* a : args)
            e->operands.push_back(a->type->isNumericShape() ? coerce(a, m_types.withElement(a->type, type->scalar)) : a);
        return e;
    }

    auto* callable = static_cast<CallableDecl*>(decl);
    const std::vector<GenericArg>& ownArgs = m_checker.genericArguments(call);

    // A requirement called through a bound: `bxdf.eval(wo, wi)`, `T.zero()`, `T(a, b)` (an `__init`
    // requirement), or a default body found on a concrete type (`t.perimeter(7)`).
    if (callable->parent && callable->parent->is<InterfaceDecl>()) {
        ir::Expr* e = newExpr(ExprOp::WitnessCall, call->type, *call);
        e->decl = callable;
        e->iface = static_cast<InterfaceDecl*>(callable->parent);
        e->genericArgs = ownArgs;
        const bool isStatic = callable->modifiers.has(ModifierKind::Static) || callable->is<ConstructorDecl>();
        if (callable->is<ConstructorDecl>()) {
            e->subject = call->type;
        } else if (!baseExpr) {
            // `sides()` inside a default body or an extension: on `this`, or on the enclosing type when static.
            ir::Expr* self = thisRef(call->span.begin);
            if (self) {
                e->subject = self->type;
                if (!isStatic) e->operands.push_back(self);
            } else if (isStatic && m_function && m_function->owner && m_function->owner->is<InterfaceDecl>()) {
                e->subject = m_types.thisType(const_cast<InterfaceDecl*>(static_cast<const InterfaceDecl*>(m_function->owner)));
            } else {
                return unsupported(*call, "calling a requirement without a value or type", call->type);
            }
        } else {
            Type* baseType = baseExpr->type;
            if (baseType && baseType->kind == TypeKind::TypeOf) {
                e->subject = baseType->element;
            } else {
                ir::Expr* self = lowerExpr(baseExpr);
                while (isBlock(self->type)) {
                    ir::Expr* d = newExpr(ExprOp::Deref, self->type->element, *baseExpr);
                    d->operands.push_back(self);
                    self = d;
                }
                e->subject = self->type;
                if (!isStatic) e->operands.push_back(self);
            }
        }
        e->ifaceArgs = m_checker.interfaceArgsOf(e->subject, e->iface);
        Substitution subst;
        subst.thisType = e->subject;
        for (size_t i = 0; callable->generics && i < callable->generics->params.size() && i < ownArgs.size(); ++i)
            subst.map.push_back({callable->generics->params[i], ownArgs[i]});
        if (e->iface->generics)
            for (size_t i = 0; i < e->iface->generics->params.size() && i < e->ifaceArgs.size(); ++i)
                subst.map.push_back({e->iface->generics->params[i], e->ifaceArgs[i]});
        const std::vector<Type*>& params = callable->checked->paramTypes;
        for (size_t i = 0; i < args.size(); ++i) {
            const bool byRef = i < callable->params.size() &&
                               (callable->params[i]->modifiers.has(ModifierKind::Out) || callable->params[i]->modifiers.has(ModifierKind::InOut));
            e->operands.push_back(byRef || i >= params.size() ? args[i] : coerce(args[i], m_checker.substitute(params[i], subst)));
        }
        return e;
    }

    auto it = m_module->functionOf.find(callable);
    if (it == m_module->functionOf.end()) return unsupported(*call, "calling '" + nameOf(callable) + "', which has no body", call->type);
    ir::Function* fn = it->second;
    // Out arguments and a [mutating] method's object are written back: not possible through a getter.
    for (size_t i = 0; i < call->args.size() && i < callable->params.size(); ++i) {
        const ModifierSet& m = callable->params[i]->modifiers;
        if ((m.has(ModifierKind::Out) || m.has(ModifierKind::InOut)) && rejectAccessorReference(call->args[i], "passing an out argument"))
            return constInt(0, call->type, call->span.begin);
    }
    if (fn->isMutating && baseExpr && rejectAccessorReference(baseExpr, "calling a [mutating] method"))
        return constInt(0, call->type, call->span.begin);
    ir::Expr* e = newExpr(ExprOp::Call, call->type, *call);
    e->callee = fn;
    std::vector<ir::Expr*> operands;
    Type* ownerType = nullptr;
    if (!fn->isStatic) {
        ir::Expr* self = nullptr;
        if (baseExpr && !(baseExpr->type && baseExpr->type->kind == TypeKind::TypeOf)) {
            self = lowerExpr(baseExpr);
            while (isBlock(self->type)) {
                ir::Expr* d = newExpr(ExprOp::Deref, self->type->element, *baseExpr);
                d->operands.push_back(self);
                self = d;
            }
        } else {
            self = thisRef(call->span.begin);  // `eval(x)` inside another method of the same struct
        }
        if (!self) return unsupported(*call, "calling an instance method without a value", call->type);
        // A method of a base struct called on a derived value: on its base part.
        const Decl* owner = fn->owner;
        if (auto* ext = owner ? owner->as<ExtensionDecl>() : nullptr) {
            Type* t = ext->targetType ? ext->targetType->type : nullptr;
            owner = structOf(stripTypeOf(t));
        }
        if (auto* ownerStruct = owner ? const_cast<StructDecl*>(owner->as<StructDecl>()) : nullptr;
            ownerStruct && structOf(self->type) && structOf(self->type) != ownerStruct) {
            ir::Expr* base = upcast(self, ownerStruct);
            if (!base) return unsupported(*call, "this call of a base struct's method", call->type);
            self = base;
        }
        ownerType = self->type;
        operands.push_back(self);
    } else if (baseExpr && baseExpr->type && baseExpr->type->kind == TypeKind::TypeOf) {
        ownerType = baseExpr->type->element;
    } else if (fn->owner && m_function && !m_function->params.empty() && m_function->params[0].isThis) {
        ownerType = m_function->params[0].type;  // a static method called from inside its struct
    } else if (fn->owner && fn->result && callable->is<ConstructorDecl>()) {
        ownerType = call->type;
    }
    // The owner's generic arguments come first (they are the callee's first generic parameters).
    const size_t ownerGenerics = fn->generics.size() - (callable->generics ? callable->generics->params.size() : 0);
    if (ownerGenerics > 0) {
        std::vector<GenericArg> lead;
        if (!ownerType || !ownerArgs(fn->owner, ownerType, lead) || lead.size() != ownerGenerics)
            return unsupported(*call, "this call of a method of a generic type", call->type);
        e->genericArgs = lead;
    }
    e->genericArgs.insert(e->genericArgs.end(), ownArgs.begin(), ownArgs.end());
    Substitution subst;
    for (size_t i = 0; i < fn->generics.size() && i < e->genericArgs.size(); ++i)
        subst.map.push_back({fn->generics[i].decl, e->genericArgs[i]});
    const size_t first = operands.size();
    for (size_t i = 0; i < args.size(); ++i) {
        const ir::Param* p = first + i < fn->params.size() ? &fn->params[first + i] : nullptr;
        // By reference only a derived struct is converted (to its base part, still assignable).
        const bool upcastOnly = p && isByReference(*p) && structOf(args[i]->type) && structOf(p->type) &&
                                structOf(args[i]->type) != structOf(p->type);
        operands.push_back(!p || (isByReference(*p) && !upcastOnly) ? args[i] : coerce(args[i], m_checker.substitute(p->type, subst)));
    }
    // Default arguments fill the missing trailing parameters.
    for (size_t i = args.size(); i < callable->params.size(); ++i) {
        ParamDecl* p = callable->params[i];
        if (!p->init) return unsupported(*call, "a call with too few arguments", call->type);
        operands.push_back(lowerInit(p->init, m_checker.substitute(fn->params[first + i].type, subst)));
    }
    e->operands = std::move(operands);
    return e;
}

}  // namespace facet::compiler::lower
