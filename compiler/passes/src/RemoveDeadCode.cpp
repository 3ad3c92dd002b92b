#include "facet/compiler/passes/RemoveDeadCode.h"

#include <set>

#include "facet/compiler/passes/IrUtil.h"

namespace facet::compiler::passes {

namespace {

class Marker {
public:
    explicit Marker(ir::Module& module) : m_module(module) {}

    void function(const ir::Function* f) {
        if (!m_functionsSeen.insert(f).second) return;
        type(f->result);
        for (const ir::Param& p : f->params) type(p.type);
        for (const ir::Local* l : f->locals) type(l->type);
        forEachExpr(f->body, [&](ir::Expr* e) {
            type(e->type);
            if (e->op == ir::ExprOp::Call && e->callee) function(e->callee);
            if (e->op == ir::ExprOp::GlobalRef && e->global) global(e->global);
        });
        m_functionOrder.push_back(const_cast<ir::Function*>(f));  // post-order: callees first
    }

    void global(const ir::Global* g) {
        if (!m_globals.insert(g).second) return;
        type(g->type);
        forEachExpr(g->init, [&](ir::Expr* e) {
            type(e->type);
            if (e->op == ir::ExprOp::GlobalRef && e->global) global(e->global);
        });
        if (g->group)
            for (const ir::Global* member : g->group->members) global(member);
    }

    void type(const ir::Type* t) {
        if (!t || !m_typesSeen.insert(t).second) return;
        if (t->kind == ast::TypeKind::Array || t->kind == ast::TypeKind::Resource) return type(t->element);
        if (const ir::StructDef* def = structOf(m_module, t))
            for (const ir::Field& f : def->fields) type(f.type);
    }

    void apply() {
        m_module.functions = m_functionOrder;
        std::vector<ir::Global*> globals;
        for (ir::Global* g : m_module.globals)
            if (m_globals.count(g)) globals.push_back(g);
        m_module.globals = std::move(globals);
        std::vector<ir::UniformGroup*> groups;
        for (ir::UniformGroup* group : m_module.groups)
            if (!group->members.empty() && m_globals.count(group->members.front())) groups.push_back(group);
        m_module.groups = std::move(groups);
        std::vector<ir::StructDef*> structs;
        for (ir::StructDef* s : m_module.structs)
            if (s->type && m_typesSeen.count(s->type)) structs.push_back(s);
        m_module.structs = std::move(structs);
    }

private:
    ir::Module& m_module;
    std::set<const ir::Function*> m_functionsSeen;
    std::vector<ir::Function*> m_functionOrder;
    std::set<const ir::Global*> m_globals;
    std::set<const ir::Type*> m_typesSeen;
};

}  // namespace

void removeDeadCode(ir::Module& module, const ir::Function& root) {
    Marker marker(module);
    marker.function(&root);
    marker.apply();
}

}  // namespace facet::compiler::passes
