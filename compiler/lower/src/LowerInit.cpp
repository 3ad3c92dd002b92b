// Lowering of initialization, with the forms the checker chose (sema/CheckInit.cpp): default values (a
// struct's `__init()`, field initializers, the base part's own default), memberwise construction, initializer
// lists (a constructor call, member by member, or read flat into the leaves), and the base part of a struct
// that inherits from another.
#include "LowererImpl.h"
#include "facet/compiler/ast/AstWalk.h"

namespace facet::compiler::lower {

namespace {

Expr* stripParens(Expr* e) {
    while (auto* p = e->as<ParenExpr>()) e = p->inner;
    return e;
}

/// The `__init` of a struct callable without arguments (the first with no parameters, else the first whose
/// parameters all have defaults), or null.
ConstructorDecl* defaultConstructorOf(StructDecl* decl, const std::vector<ExtensionDecl*>& extensions) {
    ConstructorDecl* defaulted = nullptr;
    auto scan = [&](ContainerDecl* c) -> ConstructorDecl* {
        for (Decl* m : c->members)
            if (auto* ctor = m->as<ConstructorDecl>()) {
                if (ctor->params.empty()) return ctor;
                bool allDefaulted = true;
                for (ParamDecl* p : ctor->params) allDefaulted &= p->init != nullptr;
                if (allDefaulted && !defaulted) defaulted = ctor;
            }
        return nullptr;
    };
    if (ConstructorDecl* c = scan(decl)) return c;
    for (ExtensionDecl* ext : extensions)
        if (ConstructorDecl* c = scan(ext)) return c;
    return defaulted;
}

/// True when a field's default value mentions its struct's generic parameters (a type or value of them):
/// lowered outside the struct's own methods, those would not be in scope.
bool dependsOnGenerics(const Expr& init) {
    bool depends = false;
    walkPreorder(init, [&](const Node& n) {
        auto* e = n.as<Expr>();
        if (!e || depends) return;
        if (e->type && (e->type->kind == TypeKind::GenericParam || e->type->kind == TypeKind::Associated ||
                        e->type->kind == TypeKind::This || e->type->hasSymbolicDims()))
            depends = true;
        if (e->resolvedDecl && (e->resolvedDecl->is<GenericValueParamDecl>() || e->resolvedDecl->is<GenericTypeParamDecl>()))
            depends = true;
    });
    return depends;
}

}  // namespace

ir::Expr* Lowerer::fieldDefault(const ir::Field& field, Type* fieldType, Type* structType, SourceLoc loc) {
    if (!field.decl || !field.decl->init) return defaultValue(fieldType, loc);
    StructDecl* s = structOf(structType);
    const Decl* owner = m_function ? m_function->owner : nullptr;
    if (auto* ext = owner ? owner->as<ExtensionDecl>() : nullptr)
        owner = ext->targetType && ext->targetType->type ? structOf(ext->targetType->type->kind == TypeKind::TypeOf ? ext->targetType->type->element : ext->targetType->type) : nullptr;
    const bool ownContext = owner && owner == s;
    if (!ownContext && !structType->args.empty() && dependsOnGenerics(*field.decl->init))
        return unsupported(*field.decl->init, "a field default value that depends on the struct's generic parameters, outside the struct's own methods", fieldType);
    const bool saved = m_inFieldDefault;
    m_inFieldDefault = true;
    ir::Expr* e = lowerInit(field.decl->init, fieldType);
    m_inFieldDefault = saved;
    return e;
}

std::vector<Type*> Lowerer::fieldTypes(Type* type) {
    std::vector<Type*> out;
    StructDecl* s = structOf(type);
    ir::StructDef* def = s ? m_module->structOf[s] : nullptr;
    if (!def) return out;
    Substitution subst;
    for (size_t i = 0; i < def->generics.size() && i < type->args.size(); ++i) subst.map.push_back({def->generics[i].decl, type->args[i]});
    for (const ir::Field& f : def->fields) out.push_back(subst.map.empty() ? f.type : m_checker.substitute(f.type, subst));
    return out;
}

ir::Expr* Lowerer::upcast(ir::Expr* e, StructDecl* target) {
    for (int depth = 0; e && depth < 32; ++depth) {
        StructDecl* s = structOf(e->type);
        if (!s) return nullptr;
        if (s == target) return e;
        ir::StructDef* def = m_module->structOf[s];
        if (!def || def->fields.empty() || !def->fields[0].isBase) return nullptr;
        ir::Expr* base = m_module->newExpr(ExprOp::Field, fieldTypes(e->type)[0], e->loc);
        base->index = 0;
        base->name = def->fields[0].name;
        base->operands.push_back(e);
        e = base;
    }
    return nullptr;
}

bool Lowerer::needsDefaultInit(Type* type, uint32_t depth) {
    if (!type || depth > 32) return false;
    if (type->kind == TypeKind::Array) return type->count.isConst() && needsDefaultInit(type->element, depth + 1);
    StructDecl* s = structOf(type);
    ir::StructDef* def = s ? m_module->structOf[s] : nullptr;
    if (!def) return false;
    if (defaultConstructorOf(s, m_extensions[s])) return true;
    std::vector<Type*> types = fieldTypes(type);
    for (size_t i = 0; i < def->fields.size(); ++i) {
        if (def->fields[i].decl && def->fields[i].decl->init) return true;
        if (needsDefaultInit(types[i], depth + 1)) return true;
    }
    return false;
}

ir::Expr* Lowerer::defaultValue(Type* type, SourceLoc loc) {
    if (type && type->kind == TypeKind::Array && type->count.isConst() && needsDefaultInit(type->element)) {
        ir::Expr* c = m_module->newExpr(ExprOp::Construct, type, loc);
        for (int64_t i = 0; i < type->count.value; ++i) c->operands.push_back(defaultValue(type->element, loc));
        return c;
    }
    StructDecl* s = structOf(type);
    if (!s || !needsDefaultInit(type)) return zeroValue(type, loc);
    ConstructorDecl* ctor = defaultConstructorOf(s, m_extensions[s]);
    if (!ctor) return memberDefaults(type, loc);
    auto it = m_module->functionOf.find(ctor);
    if (it == m_module->functionOf.end()) return memberDefaults(type, loc);
    ir::Function* fn = it->second;
    ir::Expr* call = m_module->newExpr(ExprOp::Call, type, loc);
    call->callee = fn;
    call->genericArgs = type->args;  // a constructor's generic parameters are its struct's
    Substitution subst;
    for (size_t i = 0; i < fn->generics.size() && i < call->genericArgs.size(); ++i) subst.map.push_back({fn->generics[i].decl, call->genericArgs[i]});
    for (size_t i = 0; i < ctor->params.size() && i < fn->params.size(); ++i)
        call->operands.push_back(lowerInit(ctor->params[i]->init, m_checker.substitute(fn->params[i].type, subst)));
    return call;
}

ir::Expr* Lowerer::memberDefaults(Type* type, SourceLoc loc) {
    StructDecl* s = structOf(type);
    ir::StructDef* def = s ? m_module->structOf[s] : nullptr;
    if (!def) return zeroValue(type, loc);
    return memberwise(type, 0, {}, loc);
}

ir::Expr* Lowerer::memberwise(Type* type, size_t count, const std::function<ir::Expr*(size_t, Type*)>& arg, SourceLoc loc) {
    size_t next = 0;
    std::function<ir::Expr*(Type*, uint32_t)> build = [&](Type* t, uint32_t depth) -> ir::Expr* {
        StructDecl* s = structOf(t);
        ir::StructDef* def = s ? m_module->structOf[s] : nullptr;
        if (!def || depth > 32) return zeroValue(t, loc);
        std::vector<Type*> types = fieldTypes(t);
        ir::Expr* c = m_module->newExpr(ExprOp::Construct, t, loc);
        for (size_t i = 0; i < def->fields.size(); ++i) {
            const ir::Field& f = def->fields[i];
            if (f.isBase) {
                // The base's members come first when they are given; otherwise the base's own default.
                c->operands.push_back(next < count ? build(types[i], depth + 1) : defaultValue(types[i], loc));
            } else if (next < count) {
                c->operands.push_back(arg(next++, types[i]));
            } else {
                c->operands.push_back(fieldDefault(f, types[i], t, loc));
            }
        }
        return c;
    };
    return build(type, 0);
}

ir::Expr* Lowerer::lowerInit(Expr* init, Type* to) {
    auto* list = stripParens(init)->as<InitListExpr>();
    if (!list) return lowerAs(init, to);
    if (list->construction) return lowerCall(list->construction);
    const SourceLoc loc = init->span.begin;
    if (structOf(to) && list->elementsAreMembers) {
        // Member by member (the checker found every element converts to its member), defaults after.
        return memberwise(to, list->elements.size(), [&](size_t i, Type* slot) { return lowerInit(list->elements[i], slot); }, loc);
    }
    if (structOf(to) && list->elements.empty()) return memberDefaults(to, loc);
    // Arrays are matched element by element when the count fits (nested lists for aggregate elements), and
    // otherwise, like structs whose members the elements do not match, read flat (HLSL's
    // `float4x4 m = {1, 0, 0, 0, ...}`); what the list leaves out takes its default.
    if (to->kind == TypeKind::Array && to->count.isConst() && list->elements.size() <= size_t(to->count.value)) {
        bool structured = true;
        // An array of aggregates written as a flat list (`S items[2] = {1, 2, 3, 4}`) is not structured.
        if (!to->element->isNumericShape())
            for (Expr* element : list->elements)
                if (!stripParens(element)->is<InitListExpr>() && element->type != to->element) structured = false;
        if (structured) {
            ir::Expr* c = m_module->newExpr(ExprOp::Construct, to, loc);
            for (int64_t i = 0; i < to->count.value; ++i) {
                if (size_t(i) < list->elements.size()) c->operands.push_back(lowerInit(list->elements[size_t(i)], to->element));
                else c->operands.push_back(defaultValue(to->element, loc));
            }
            return c;
        }
    }
    std::vector<Expr*> flat;
    std::function<void(InitListExpr*)> flatten = [&](InitListExpr* l) {
        for (Expr* element : l->elements) {
            if (auto* nested = stripParens(element)->as<InitListExpr>()) flatten(nested);
            else flat.push_back(element);
        }
    };
    flatten(list);
    std::vector<ir::Expr*> leaves;
    for (Expr* element : flat) leaves.push_back(lowerExpr(element));
    size_t next = 0;
    uint32_t component = 0;  // of leaves[next] when it is a vector or matrix read one scalar at a time
    auto scalarOf = [&](ir::Expr* leaf, uint32_t index) -> ir::Expr* {
        Type* t = leaf->type;
        Type* scalar = m_types.scalar(t->scalar);
        if (t->kind == TypeKind::Matrix) {
            ir::Expr* row = m_module->newExpr(ExprOp::Index, m_types.vector(t->scalar, t->cols), leaf->loc);
            row->operands = {leaf, constInt(index / t->cols, m_types.intType(), leaf->loc)};
            leaf = row;
            index %= t->cols;
        }
        ir::Expr* s = m_module->newExpr(ExprOp::Swizzle, scalar, leaf->loc);
        s->index = 1;
        s->swizzle[0] = uint8_t(index);
        s->operands.push_back(leaf);
        return s;
    };
    auto takeScalar = [&](Type* want) -> ir::Expr* {
        ir::Expr* leaf = leaves[next];
        Type* t = leaf->type;
        if (!t || !(t->kind == TypeKind::Vector || t->kind == TypeKind::Matrix) || t->hasSymbolicDims()) {
            ++next;
            return coerce(leaf, want);
        }
        ir::Expr* s = scalarOf(leaf, component);
        if (++component == ast::elementCount(t)) {
            ++next;
            component = 0;
        }
        return coerce(s, want);
    };
    std::function<ir::Expr*(Type*, const ir::Field*, Type*)> build = [&](Type* type, const ir::Field* field, Type* owner) -> ir::Expr* {
        if (next >= leaves.size()) return field ? fieldDefault(*field, type, owner, loc) : defaultValue(type, loc);
        if (type->kind == TypeKind::Scalar || type->kind == TypeKind::Enum) return takeScalar(type);
        // A whole value of the type among the leaves (`S items[2] = {a, b}`, a float4 for a float4) is one element.
        if (component == 0 && (leaves[next]->type == type || (type->isNumericShape() && leaves[next]->type->sameShape(type) && type->kind != TypeKind::Scalar)))
            return coerce(leaves[next++], type);
        ir::Expr* c = m_module->newExpr(ExprOp::Construct, type, loc);
        if (type->kind == TypeKind::Vector || type->kind == TypeKind::Matrix) {
            const uint32_t n = ast::elementCount(type);
            for (uint32_t i = 0; i < n; ++i) c->operands.push_back(next < leaves.size() ? takeScalar(m_types.scalar(type->scalar)) : zeroValue(m_types.scalar(type->scalar), loc));
        } else if (type->kind == TypeKind::Array && type->count.isConst()) {
            for (int64_t i = 0; i < type->count.value; ++i) c->operands.push_back(build(type->element, nullptr, nullptr));
        } else if (StructDecl* s = structOf(type); s && m_module->structOf[s]) {
            std::vector<Type*> types = fieldTypes(type);
            const std::vector<ir::Field>& fields = m_module->structOf[s]->fields;
            for (size_t i = 0; i < fields.size(); ++i) c->operands.push_back(build(types[i], &fields[i], type));
        }
        return c;
    };
    ir::Expr* result = build(to, nullptr, nullptr);
    if (next < leaves.size()) unsupported(*init, "an initializer list with more elements than its type", nullptr);
    return result;
}

ir::Function* Lowerer::inheritedWitness(ir::Function* method, StructDecl& s, Type* conformer) {
    ir::StructDef* def = m_module->structOf[&s];
    const size_t ownGenerics = method->decl && method->decl->generics ? method->decl->generics->params.size() : 0;
    if (!def || ownGenerics > 0) {
        unsupported(s, "a generic requirement satisfied by a generic method of a base struct", nullptr);
        return nullptr;
    }
    ir::Function* f = m_module->newFunction();
    f->name = method->name;
    f->qualifiedName = def->name + "." + method->name + "#inherited";
    f->decl = method->decl;
    f->owner = &s;
    f->isStatic = false;
    f->isMutating = method->isMutating;
    f->params = method->params;
    f->params[0].type = conformer;
    // A generic conformer's thunk has its generic parameters; the method gets those of the base part's type
    // (`GB<T>` of `struct GD<T> : GB<T>`), and its types are seen with them.
    f->generics = def->generics;
    const SourceLoc loc = s.span.begin;
    ir::Expr* self = m_module->newExpr(ExprOp::ParamRef, conformer, loc);
    self->index = 0;
    ir::Expr* base = upcast(self, structOf(method->params[0].type));
    if (!base || base->type->args.size() != method->generics.size()) {
        unsupported(s, "this conformance through a base struct", nullptr);
        return nullptr;
    }
    Substitution subst;
    for (size_t i = 0; i < method->generics.size(); ++i) subst.map.push_back({method->generics[i].decl, base->type->args[i]});
    auto seen = [&](Type* t) { return subst.map.empty() || !t ? t : m_checker.substitute(t, subst); };
    for (size_t i = 1; i < f->params.size(); ++i) f->params[i].type = seen(f->params[i].type);
    f->result = seen(method->result);
    ir::Expr* call = m_module->newExpr(ExprOp::Call, f->result, loc);
    call->callee = method;
    call->genericArgs = base->type->args;
    call->operands.push_back(base);
    for (uint32_t i = 1; i < f->params.size(); ++i) {
        ir::Expr* p = m_module->newExpr(ExprOp::ParamRef, f->params[i].type, loc);
        p->index = i;
        call->operands.push_back(p);
    }
    ir::Stmt* body = m_module->newStmt(StmtOp::Block, loc);
    const bool isVoid = !f->result || f->result == m_types.voidType();
    if (isVoid) {
        ir::Stmt* eval = m_module->newStmt(StmtOp::Eval, loc);
        eval->expr = call;
        body->children.push_back(eval);
    } else {
        ir::Stmt* ret = m_module->newStmt(StmtOp::Return, loc);
        ret->expr = call;
        body->children.push_back(ret);
    }
    f->body = body;
    m_module->functions.push_back(f);
    return f;
}

}  // namespace facet::compiler::lower
