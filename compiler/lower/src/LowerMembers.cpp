// Lowering of Slang's members beyond fields and methods. A property's or subscript's `get` and `set`
// accessors are member functions (`set` with an inout `this`, its value last); a read calls the getter, an
// assignment the setter, `op=` and ++/-- the setter with the getter's value combined (the object and indices
// are then evaluated twice, so they must be free of side effects). A `ref` accessor whose body returns a
// variable is inlined: the access is that variable, readable and writable like any other. Calls through an
// interface bound are witness calls keyed by the requirement's accessor (the property itself for an implied
// getter); a field that satisfies a property requirement gets accessor functions made for it here.
#include "LowererImpl.h"
#include "facet/compiler/ast/Members.h"
#include "facet/compiler/sema/Conversions.h"

namespace facet::compiler::lower {

namespace {

/// Whether an intrinsic writes one of its arguments (atomics, sincos, modf ...): such a call has side effects.
bool writesAnArgument(const sema::Intrinsic& intrinsic, size_t argCount) {
    for (size_t i = 0; i < argCount; ++i)
        if (sema::isIntrinsicReference(intrinsic, i, argCount)) return true;
    return false;
}

Expr* stripParens(Expr* e) {
    while (auto* p = e->as<ParenExpr>()) e = p->inner;
    return e;
}

bool isBlock(const Type* t) { return t && t->kind == TypeKind::Resource && sema::isBlockResource(t->resource) && t->element; }

std::string accessorSuffix(AccessorKind kind) {
    switch (kind) {
        case AccessorKind::Get: return "get";
        case AccessorKind::Set: return "set";
        default: return "ref";
    }
}

}  // namespace

std::string Lowerer::accessorFunctionName(const AccessorDecl& accessor) {
    const Decl* owner = accessor.parent;
    std::string member = owner && owner->is<SubscriptDecl>() ? "subscript" : owner ? nameOf(owner) : "accessor";
    return member + "_" + accessorSuffix(accessor.accessorKind);
}

std::vector<ParamDecl*> Lowerer::loweredParams(const CallableDecl& decl) {
    std::vector<ParamDecl*> out;
    if (auto* acc = decl.as<AccessorDecl>()) {
        // A subscript's indices first, then a setter's value (written, or the implicit `newValue`).
        if (auto* sub = acc->parent ? acc->parent->as<SubscriptDecl>() : nullptr) out.assign(sub->params.begin(), sub->params.end());
        for (ParamDecl* p : acc->params) out.push_back(p);
        if (acc->implicitValue) out.push_back(acc->implicitValue);
        return out;
    }
    out.assign(decl.params.begin(), decl.params.end());
    return out;
}

void Lowerer::declareAccessors(Decl& member, Decl* owner, const std::string& prefix) {
    for (AccessorDecl* acc : accessorsOf(&member))
        if (acc->accessorKind != AccessorKind::Ref) declareFunction(*acc, owner, prefix);  // `ref` is inlined
}

std::optional<Lowerer::AccessorUse> Lowerer::accessorUse(Expr* expr) {
    expr = stripParens(expr);
    Decl* d = m_checker.resolvedDecl(expr);
    if (!d) return std::nullopt;
    AccessorUse use;
    use.at = expr;
    use.member = d;
    if (d->is<PropertyDecl>()) {
        if (auto* m = expr->as<MemberExpr>()) use.base = m->base;
        else if (!expr->is<NameExpr>()) return std::nullopt;
        return use;
    }
    if (d->is<SubscriptDecl>() && expr->is<IndexExpr>()) {
        auto* ix = static_cast<IndexExpr*>(expr);
        use.base = ix->base;
        use.indices = subscriptIndices(ix);
        return use;
    }
    return std::nullopt;
}

bool Lowerer::hasSideEffects(Expr* e) {
    if (!e) return false;
    e = stripParens(e);
    switch (e->kind) {
        case NodeKind::AssignExpr: return true;
        case NodeKind::UnaryExpr: {
            auto* u = static_cast<UnaryExpr*>(e);
            return u->op == UnaryOp::PreIncrement || u->op == UnaryOp::PreDecrement || u->op == UnaryOp::PostIncrement ||
                   u->op == UnaryOp::PostDecrement || hasSideEffects(u->operand);
        }
        case NodeKind::CallExpr: {
            // Calls of functions may write anything; intrinsics other than atomics and constructions do not.
            auto* c = static_cast<CallExpr*>(e);
            const sema::Intrinsic* intrinsic = m_checker.resolvedIntrinsic(c);
            Decl* d = m_checker.resolvedDecl(c);
            if ((d && (d->is<FuncDecl>() || d->is<ConstructorDecl>())) ||
                (intrinsic && writesAnArgument(*intrinsic, c->args.size())))
                return true;
            for (Expr* a : c->args)
                if (hasSideEffects(a)) return true;
            return false;
        }
        case NodeKind::BinaryExpr: {
            auto* b = static_cast<BinaryExpr*>(e);
            return m_checker.operatorCall(b) || hasSideEffects(b->lhs) || hasSideEffects(b->rhs);
        }
        case NodeKind::MemberExpr: return hasSideEffects(static_cast<MemberExpr*>(e)->base);
        case NodeKind::IndexExpr: {
            auto* ix = static_cast<IndexExpr*>(e);
            // A getter is a call of the user's code.
            if (Decl* d = m_checker.resolvedDecl(ix); d && d->is<SubscriptDecl>() && !findAccessor(d, AccessorKind::Ref)) return true;
            return hasSideEffects(ix->base) || hasSideEffects(ix->index);
        }
        case NodeKind::ConditionalExpr: {
            auto* c = static_cast<ConditionalExpr*>(e);
            return hasSideEffects(c->condition) || hasSideEffects(c->thenExpr) || hasSideEffects(c->elseExpr);
        }
        case NodeKind::CastExpr: return hasSideEffects(static_cast<CastExpr*>(e)->operand);
        default: return false;
    }
}

Expr* Lowerer::accessorInPath(Expr* lvalue) {
    for (Expr* e = stripParens(lvalue);; e = stripParens(e)) {
        if (auto use = accessorUse(e); use && !findAccessor(use->member, AccessorKind::Ref)) return e;
        if (auto* m = e->as<MemberExpr>()) e = m->base;
        else if (auto* ix = e->as<IndexExpr>()) e = ix->base;
        else return nullptr;
    }
}

bool Lowerer::rejectAccessorReference(Expr* lvalue, const char* what) {
    Expr* through = accessorInPath(lvalue);
    if (!through) return false;
    Decl* d = m_checker.resolvedDecl(through);
    std::string member = d && d->is<PropertyDecl>() ? "the property '" + nameOf(d) + "'" : std::string("a subscript");
    unsupported(*lvalue, std::string(what) + " through " + member + " (it has get/set accessors, no 'ref' to a variable)", nullptr);
    return true;
}

ir::Expr* Lowerer::accessorSelf(const AccessorUse& use) {
    if (!use.base) return thisRef(use.at->span.begin);
    ir::Expr* self = lowerExpr(use.base);
    while (isBlock(self->type)) {
        ir::Expr* d = newExpr(ExprOp::Deref, self->type->element, *use.base);
        d->operands.push_back(self);
        self = d;
    }
    return self;
}

ir::Expr* Lowerer::callAccessor(const AccessorUse& use, Decl* key, std::vector<ir::Expr*> extra, Type* result) {
    const Node& at = *use.at;
    if (use.member->modifiers.has(ModifierKind::Static)) return unsupported(at, "static properties and subscripts", result);
    ir::Expr* self = accessorSelf(use);
    if (!self) return unsupported(at, "this use of '" + nameOf(use.member) + "' outside a member of its type", result);
    std::vector<ir::Expr*> args;
    for (Expr* index : use.indices) args.push_back(lowerExpr(index));
    // Default indices of a subscript fill the missing trailing ones.
    auto* sub = use.member->as<SubscriptDecl>();
    for (size_t i = use.indices.size(); sub && i < sub->params.size(); ++i) {
        if (!sub->params[i]->init) return unsupported(at, "a subscript with too few indices", result);
        args.push_back(lowerInit(sub->params[i]->init, sub->checked->paramTypes[i]));
    }
    for (ir::Expr* e : extra) args.push_back(e);
    // What each argument converts to: the indices' types, then the value's (the member's type).
    std::vector<Type*> want;
    if (sub) want = sub->checked->paramTypes;
    want.push_back(typeOf(use.member));
    Decl* owner = use.member->parent;
    if (owner && owner->is<InterfaceDecl>()) {
        ir::Expr* e = newExpr(ExprOp::WitnessCall, result, at);
        e->decl = key;
        e->iface = static_cast<InterfaceDecl*>(owner);
        e->subject = self->type;
        e->operands.push_back(self);
        Substitution subst;
        subst.thisType = self->type;
        for (size_t i = 0; i < args.size(); ++i)
            e->operands.push_back(i < want.size() ? coerce(args[i], m_checker.substitute(want[i], subst)) : args[i]);
        return e;
    }
    auto it = m_module->functionOf.find(key);
    if (it == m_module->functionOf.end()) return unsupported(at, "calling an accessor of '" + nameOf(use.member) + "', which has no body", result);
    ir::Function* fn = it->second;
    ir::Expr* e = newExpr(ExprOp::Call, result, at);
    e->callee = fn;
    if (!fn->generics.empty()) {
        if (!self->type || self->type->args.size() != fn->generics.size())
            return unsupported(at, "this accessor of a member of a generic type", result);
        e->genericArgs = self->type->args;
    }
    Substitution subst;
    for (size_t i = 0; i < fn->generics.size() && i < e->genericArgs.size(); ++i) subst.map.push_back({fn->generics[i].decl, e->genericArgs[i]});
    e->operands.push_back(self);
    for (size_t i = 0; i < args.size(); ++i)
        e->operands.push_back(i + 1 < fn->params.size() ? coerce(args[i], m_checker.substitute(fn->params[i + 1].type, subst)) : args[i]);
    return e;
}

ir::Expr* Lowerer::lowerAccessorRead(const AccessorUse& use) {
    if (AccessorDecl* ref = findAccessor(use.member, AccessorKind::Ref)) return inlineRef(use, *ref);
    Decl* key = findAccessor(use.member, AccessorKind::Get);
    if (!key && accessorsOf(use.member).empty()) key = use.member;  // an interface's implied getter
    if (!key) return unsupported(*use.at, "reading '" + nameOf(use.member) + "', which has no getter", use.at->type);
    return callAccessor(use, key, {}, use.at->type);
}

ir::Expr* Lowerer::lowerAccessorWrite(const AccessorUse& use, Expr* whole, std::optional<BinaryOp> combine, Expr* rhs,
                                      const CallExpr* overloaded, bool discarded) {
    Decl* set = findAccessor(use.member, AccessorKind::Set);
    if (!set) return unsupported(*whole, "writing '" + nameOf(use.member) + "', which has no setter", whole->type);
    // The setter returns nothing: its assignment has no value to use.
    if (!discarded) return unsupported(*whole, "the value of an assignment to a property or subscript", whole->type);
    ir::Expr* value = nullptr;
    if (!combine && !overloaded) {
        value = lowerExpr(rhs);
    } else {
        // `op=` and ++/-- read the member first: the object and indices are evaluated twice.
        bool effects = hasSideEffects(use.base);
        for (Expr* i : use.indices) effects = effects || hasSideEffects(i);
        if (effects)
            return unsupported(*whole, "a compound assignment to a property or subscript whose object or indices have side effects", whole->type);
        if (overloaded) {
            value = lowerCall(const_cast<CallExpr*>(overloaded));
        } else {
            ir::Expr* current = lowerAccessorRead(use);
            ir::Expr* operand = rhs ? lowerExpr(rhs) : constInt(1, m_types.intType(), whole->span.begin);
            Type* common = current->type && operand->type && current->type->isNumericShape() && operand->type->isNumericShape()
                               ? sema::commonNumericType(m_types, current->type, operand->type, true)
                               : nullptr;
            if (!common) return unsupported(*whole, "this compound assignment to a property or subscript", whole->type);
            value = newExpr(ExprOp::Binary, common, *whole);
            value->binaryOp = *combine;
            value->operands = {coerce(current, common), coerce(operand, common)};
        }
    }
    // callAccessor converts the value to the setter's parameter type as the object's type arguments make it
    // (a generic struct's `T` is `int` for Pair<int>); converting to the declared `T` here would leave a
    // conversion to a generic type behind.
    return callAccessor(use, set, {value}, m_types.voidType());
}

ir::Expr* Lowerer::inlineRef(const AccessorUse& use, AccessorDecl& ref) {
    Type* result = use.at->type;
    auto* body = ref.body;
    auto* ret = body && body->stmts.size() == 1 ? body->stmts[0]->as<ReturnStmt>() : nullptr;
    if (!ret || !ret->value)
        return unsupported(*use.at, "a 'ref' accessor whose body is not one 'return' of a variable", result);
    if (use.member->parent && use.member->parent->is<InterfaceDecl>())
        return unsupported(*use.at, "a 'ref' accessor required by an interface", result);
    // The object and indices stand wherever the body names `this` and the indices: each use evaluates them.
    bool effects = hasSideEffects(use.base);
    for (Expr* i : use.indices) effects = effects || hasSideEffects(i);
    if (effects) return unsupported(*use.at, "a 'ref' accessor used with an object or indices that have side effects", result);
    InlineFrame frame;
    frame.base = use.base;
    frame.outer = m_inline;
    frame.at = use.at;
    if (auto* sub = use.member->as<SubscriptDecl>()) {
        for (size_t i = 0; i < sub->params.size(); ++i) {
            Expr* arg = i < use.indices.size() ? use.indices[i] : sub->params[i]->init;
            if (!arg) return unsupported(*use.at, "a subscript with too few indices", result);
            frame.args[sub->params[i]] = arg;
        }
    }
    // A generic owner's body is typed in terms of its parameters: the inlined access is made concrete with
    // the object's arguments.
    Substitution subst;
    ir::Expr* self = nullptr;
    if (auto* s = use.member->parent ? use.member->parent->as<StructDecl>() : nullptr; s && s->generics) {
        self = accessorSelf(use);
        if (self && self->type)
            for (size_t i = 0; i < s->generics->params.size() && i < self->type->args.size(); ++i)
                subst.map.push_back({s->generics->params[i], self->type->args[i]});
    }
    m_inline = &frame;
    ir::Expr* e = lowerExpr(ret->value);
    m_inline = frame.outer;
    if (!subst.map.empty()) {
        std::vector<ir::Expr*> stack{e};
        while (!stack.empty()) {
            ir::Expr* x = stack.back();
            stack.pop_back();
            x->type = m_checker.substitute(x->type, subst);
            for (ir::Expr* o : x->operands) stack.push_back(o);
        }
    }
    return e;
}

ir::Expr* Lowerer::inlinedArgument(const Decl* param) {
    if (!m_inline) return nullptr;
    auto it = m_inline->args.find(param);
    if (it == m_inline->args.end()) return nullptr;
    // An index is the caller's expression, lowered where the caller stands.
    InlineFrame* frame = m_inline;
    m_inline = frame->outer;
    ir::Expr* e = lowerExpr(it->second);
    m_inline = frame;
    return e;
}

ir::Expr* Lowerer::inlinedThis(SourceLoc loc) {
    InlineFrame* frame = m_inline;
    m_inline = frame->outer;
    ir::Expr* e = frame->base ? accessorSelf(AccessorUse{frame->at, nullptr, frame->base, {}}) : thisRef(loc);
    m_inline = frame;
    return e;
}

ir::Function* Lowerer::fieldAccessor(StructDecl& conformer, VarDecl& field, AccessorKind kind) {
    auto key = std::make_pair(static_cast<const Decl*>(&field), kind);
    if (auto it = m_fieldAccessors.find(key); it != m_fieldAccessors.end()) return it->second;
    ir::StructDef* def = m_module->structOf[&conformer];
    int index = fieldIndex(&conformer, &field);
    if (!def || index < 0) return nullptr;
    ir::Function* f = m_module->newFunction();
    f->name = nameOf(&field) + "_" + accessorSuffix(kind);
    f->qualifiedName = def->name + "." + f->name;
    f->owner = &conformer;
    f->generics = def->generics;
    f->isStatic = false;
    f->isMutating = kind == AccessorKind::Set;
    std::vector<GenericArg> args;
    for (const ir::GenericParam& g : def->generics) {
        GenericArg a;
        if (g.isValue) a.value = IntVal::ofParam(static_cast<const GenericValueParamDecl*>(g.decl));
        else a.type = m_types.genericParam(const_cast<GenericTypeParamDecl*>(static_cast<const GenericTypeParamDecl*>(g.decl)));
        args.push_back(a);
    }
    Type* self = m_types.declType(TypeKind::Struct, &conformer, std::move(args));
    Type* type = def->fields[size_t(index)].type;
    ir::Param thisParam;
    thisParam.name = "this";
    thisParam.type = self;
    thisParam.isThis = true;
    thisParam.direction = f->isMutating ? ir::ParamDirection::InOut : ir::ParamDirection::In;
    f->params.push_back(thisParam);
    SourceLoc loc = field.span.begin;
    ir::Expr* selfRef = m_module->newExpr(ExprOp::ParamRef, self, loc);
    ir::Expr* access = m_module->newExpr(ExprOp::Field, type, loc);
    access->index = uint32_t(index);
    access->name = field.name.text();
    access->operands.push_back(selfRef);
    ir::Stmt* body = m_module->newStmt(StmtOp::Block, loc);
    if (kind == AccessorKind::Get) {
        f->result = type;
        ir::Stmt* ret = m_module->newStmt(StmtOp::Return, loc);
        ret->expr = access;
        body->children.push_back(ret);
    } else {
        f->result = m_types.voidType();
        ir::Param value;
        value.name = "newValue";
        value.type = type;
        f->params.push_back(value);
        ir::Expr* valueRef = m_module->newExpr(ExprOp::ParamRef, type, loc);
        valueRef->index = 1;
        ir::Expr* assign = m_module->newExpr(ExprOp::Assign, type, loc);
        assign->operands = {access, valueRef};
        ir::Stmt* eval = m_module->newStmt(StmtOp::Eval, loc);
        eval->expr = assign;
        body->children.push_back(eval);
    }
    f->body = body;
    m_module->functions.push_back(f);
    m_fieldAccessors[key] = f;
    return f;
}

void Lowerer::addAccessorWitnesses(ir::WitnessTable& table, StructDecl& conformer, Type* conformerType, Decl& requirement,
                                   Decl& witness) {
    for (AccessorKind kind : {AccessorKind::Get, AccessorKind::Set}) {
        Decl* key = findAccessor(&requirement, kind);
        if (!key && kind == AccessorKind::Get && accessorsOf(&requirement).empty()) key = &requirement;
        if (!key) continue;
        ir::Function* fn = nullptr;
        if (auto* field = witness.as<VarDecl>()) {
            fn = fieldAccessor(conformer, *field, kind);
        } else if (AccessorDecl* acc = findAccessor(&witness, kind)) {
            auto it = m_module->functionOf.find(acc);
            if (it != m_module->functionOf.end()) fn = it->second;
            // An accessor a base struct declares: called on the conformer's base part.
            const Decl* owner = fn ? fn->owner : nullptr;
            if (auto* ext = owner ? owner->as<ExtensionDecl>() : nullptr) {
                Type* t = ext->targetType ? ext->targetType->type : nullptr;
                if (t && t->kind == TypeKind::TypeOf) t = t->element;
                owner = structOf(t);
            }
            if (fn && owner && owner != &conformer) fn = inheritedWitness(fn, conformer, conformerType);
        }
        if (fn) table.entries[key] = ir::Witness{fn, nullptr};
    }
}

}  // namespace facet::compiler::lower
