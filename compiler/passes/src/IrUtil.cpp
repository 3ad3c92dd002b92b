#include "facet/compiler/passes/IrUtil.h"

#include <algorithm>

namespace facet::compiler::passes {

using ast::ResourceKind;
using ast::TypeKind;

bool isResourceType(const ir::Type* type) {
    return type && type->kind == TypeKind::Resource && type->resource != ResourceKind::String;
}

bool isLeafResource(const ir::Type* type) {
    return isResourceType(type) && type->resource != ResourceKind::ParameterBlock &&
           type->resource != ResourceKind::ConstantBuffer;
}

const ir::StructDef* structOf(const ir::Module& module, const ir::Type* type) {
    auto it = module.instanceOf.find(type);
    return it == module.instanceOf.end() ? nullptr : it->second;
}

bool holdsResources(const ir::Module& module, const ir::Type* type) {
    if (!type) return false;
    if (isResourceType(type)) return true;
    if (type->kind == TypeKind::Array) return holdsResources(module, type->element);
    if (type->kind != TypeKind::Struct) return false;
    const ir::StructDef* def = structOf(module, type);
    if (!def) return false;
    for (const ir::Field& f : def->fields)
        if (holdsResources(module, f.type)) return true;
    return false;
}

bool holdsData(const ir::Module& module, const ir::Type* type) {
    if (!type) return false;
    switch (type->kind) {
        case TypeKind::Scalar:
        case TypeKind::Vector:
        case TypeKind::Matrix:
        case TypeKind::Enum:
            return true;
        case TypeKind::Array:
            return holdsData(module, type->element);
        case TypeKind::Struct: {
            const ir::StructDef* def = structOf(module, type);
            if (!def) return false;
            for (const ir::Field& f : def->fields)
                if (holdsData(module, f.type)) return true;
            return false;
        }
        default:
            return false;
    }
}

ir::Expr* IrCloner::expr(const ir::Expr* in) {
    if (!in) return nullptr;
    ir::Expr* out = m_module.newExpr(in->op, in->type, in->loc);
    *out = *in;
    for (ir::Expr*& o : out->operands) o = expr(o);
    if (out->local)
        if (auto it = locals.find(out->local); it != locals.end()) out->local = it->second;
    return out;
}

ir::Stmt* IrCloner::stmt(const ir::Stmt* in) {
    if (!in) return nullptr;
    ir::Stmt* out = m_module.newStmt(in->op, in->loc);
    *out = *in;
    out->expr = expr(in->expr);
    out->step = expr(in->step);
    out->init = stmt(in->init);
    out->body = stmt(in->body);
    out->elseBody = stmt(in->elseBody);
    for (ir::Stmt*& c : out->children) c = stmt(c);
    if (out->local)
        if (auto it = locals.find(out->local); it != locals.end()) out->local = it->second;
    return out;
}

ir::Function* cloneFunction(ir::Module& module, const ir::Function& from) {
    ir::Function* to = module.newFunction();
    to->name = from.name;
    to->qualifiedName = from.qualifiedName;
    to->decl = from.decl;
    to->owner = from.owner;
    to->params = from.params;
    to->result = from.result;
    to->resultSemantic = from.resultSemantic;
    to->isStatic = from.isStatic;
    to->isMutating = from.isMutating;
    to->stage = from.stage;
    for (int i = 0; i < 3; ++i) to->numThreads[i] = from.numThreads[i];
    IrCloner cloner(module);
    for (const ir::Local* l : from.locals) cloner.locals[l] = module.newLocal(*to, l->name, l->type, l->decl);
    to->body = cloner.stmt(from.body);
    return to;
}

}  // namespace facet::compiler::passes

namespace facet::compiler::passes {

TypeSource::TypeSource(const ir::Module& module, ast::TypeContext& fallback) : m_fallback(fallback) {
    for (const ir::Global* g : module.globals) note(g->type);
    for (const ir::Function* f : module.functions) {
        note(f->result);
        for (const ir::Param& p : f->params) note(p.type);
        forEachExpr(f->body, [&](ir::Expr* e) { note(e->type); });
    }
}

void TypeSource::note(ir::Type* t) {
    if (!t || std::find(m_known.begin(), m_known.end(), t) != m_known.end()) return;
    m_known.push_back(t);
    if (t->kind == ast::TypeKind::Array) note(t->element);
}

ir::Type* TypeSource::scalar(ast::ScalarKind kind) {
    for (ir::Type* t : m_known)
        if (t->kind == ast::TypeKind::Scalar && t->scalar == kind) return t;
    ir::Type* t = m_fallback.scalar(kind);
    m_known.push_back(t);
    return t;
}

ir::Type* TypeSource::vector(ast::ScalarKind kind, uint32_t size) {
    if (size == 1) return scalar(kind);
    for (ir::Type* t : m_known)
        if (t->kind == ast::TypeKind::Vector && t->scalar == kind && t->cols == size && !t->hasSymbolicDims()) return t;
    ir::Type* t = m_fallback.vector(kind, size);
    m_known.push_back(t);
    return t;
}

ir::Type* TypeSource::array(ir::Type* element, uint32_t count) {
    for (ir::Type* t : m_known)
        if (t->kind == ast::TypeKind::Array && t->element == element && t->count.isConst() && t->count.value == count)
            return t;
    ir::Type* t = m_fallback.array(element, ast::IntVal::constant(count));
    m_known.push_back(t);
    return t;
}

std::unique_ptr<ir::Module> cloneModule(const ir::Module& from,
                                        std::map<const ir::Function*, ir::Function*>* functionMap) {
    auto to = std::make_unique<ir::Module>();
    std::map<const ir::StructDef*, ir::StructDef*> structs;
    for (const ir::StructDef* s : from.structs) {
        ir::StructDef* c = to->newStruct();
        *c = *s;
        structs[s] = c;
        to->structs.push_back(c);
    }
    for (const auto& [type, def] : from.instanceOf)
        if (structs.count(def)) to->instanceOf[type] = structs[def];
    std::map<const ir::Global*, ir::Global*> globals;
    for (const ir::Global* g : from.globals) {
        ir::Global* c = to->newGlobal();
        *c = *g;
        globals[g] = c;
        to->globals.push_back(c);
    }
    for (const ir::UniformGroup* group : from.groups) {
        ir::UniformGroup* c = to->newGroup();
        *c = *group;
        for (ir::Global*& m : c->members) m = globals.count(m) ? globals[m] : m;
        for (ir::Global* m : c->members) m->group = c;
        to->groups.push_back(c);
    }
    std::map<const ir::Function*, ir::Function*> functions;
    for (const ir::Function* f : from.functions) {
        ir::Function* c = cloneFunction(*to, *f);
        functions[f] = c;
        to->functions.push_back(c);
    }
    auto remap = [&](ir::Expr* e) {
        if (e->global && globals.count(e->global)) e->global = globals[e->global];
        if (e->callee && functions.count(e->callee)) e->callee = functions[e->callee];
    };
    IrCloner cloner(*to);
    for (ir::Global* g : to->globals) {
        g->init = cloner.expr(g->init);
        forEachExpr(g->init, remap);
    }
    for (ir::Function* f : to->functions) forEachExpr(f->body, remap);
    for (const auto& [decl, g] : from.globalOf)
        if (globals.count(g)) to->globalOf[decl] = globals[g];
    for (const auto& [decl, f] : from.functionOf)
        if (functions.count(f)) to->functionOf[decl] = functions[f];
    for (const auto& [decl, s] : from.structOf)
        if (structs.count(s)) to->structOf[decl] = structs[s];
    if (functionMap) *functionMap = std::move(functions);
    return to;
}

}  // namespace facet::compiler::passes
