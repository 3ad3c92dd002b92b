// Lowering of statements and local declarations.
#include "LowererImpl.h"

namespace facet::compiler::lower {

namespace {

ir::LoopHint loopHintOf(const Stmt& s) {
    for (const Attribute* a : s.attributes) {
        if (a->name.text() == "unroll") return ir::LoopHint::Unroll;
        if (a->name.text() == "loop") return ir::LoopHint::Loop;
    }
    return ir::LoopHint::None;
}

}  // namespace

void Lowerer::lowerLocalDecl(Decl* decl, std::vector<ir::Stmt*>& out) {
    auto* var = decl->as<VarDecl>();
    if (!var) return;  // local structs and typedefs need no code
    Type* type = typeOf(var);
    if (var->modifiers.has(ModifierKind::Static) && !var->modifiers.has(ModifierKind::Const)) {
        unsupported(*var, "function-local `static` variables", nullptr);
        return;
    }
    ir::Local* local = m_module->newLocal(*m_function, nameOf(var), type, var);
    m_locals[var] = local;
    ir::Stmt* s = m_module->newStmt(StmtOp::Var, var->span.begin);
    s->local = local;
    if (var->init) s->expr = lowerInit(var->init, type);
    else if (ConstructorDecl* ctor = m_checker.defaultConstructorRequirement(type)) {
        // `T t;` where T's bounds require `__init()`: it runs, on whatever type T becomes.
        ir::Expr* e = newExpr(ExprOp::WitnessCall, type, *var);
        e->decl = ctor;
        e->iface = static_cast<InterfaceDecl*>(ctor->parent);
        e->subject = type;
        e->ifaceArgs = m_checker.interfaceArgsOf(type, e->iface);
        s->expr = e;
    }
    else if (isTypeParameter(type) && m_checker.isDefaultInitializable(type))
        s->expr = genericDefault(type, var->span.begin);  // `T t;` with T : IDefaultInitializable
    else if (needsDefaultInit(type)) s->expr = defaultValue(type, var->span.begin);  // `S s;` runs S's `__init()`
    out.push_back(s);
}

ir::Stmt* Lowerer::lowerStmt(Stmt* stmt) {
    switch (stmt->kind) {
        case NodeKind::ForStmt:
        case NodeKind::WhileStmt:
        case NodeKind::DoWhileStmt:
        case NodeKind::SwitchStmt: return lowerBreakable(stmt);
        case NodeKind::BreakStmt: return lowerBreak(static_cast<BreakStmt*>(stmt));
        default: return lowerStmtKind(stmt);
    }
}

ir::Stmt* Lowerer::lowerStmtKind(Stmt* stmt) {
    SourceLoc loc = stmt->span.begin;
    auto condition = [&](Expr* e) {
        ir::Expr* c = lowerExpr(e);
        return coerce(c, c->type && c->type->isNumericShape() ? m_types.withElement(c->type, ScalarKind::Bool) : m_types.boolType());
    };
    switch (stmt->kind) {
        case NodeKind::BlockStmt: {
            ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
            for (Stmt* child : static_cast<BlockStmt*>(stmt)->stmts) {
                if (auto* d = child->as<DeclStmt>()) {
                    for (Decl* decl : d->decls) lowerLocalDecl(decl, block->children);
                    continue;
                }
                if (child->is<EmptyStmt>()) continue;
                block->children.push_back(lowerStmt(child));
            }
            return block;
        }
        case NodeKind::DeclStmt: {
            ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
            for (Decl* decl : static_cast<DeclStmt*>(stmt)->decls) lowerLocalDecl(decl, block->children);
            return block;
        }
        case NodeKind::ExprStmt: {
            if (auto* assign = static_cast<ExprStmt*>(stmt)->expr->as<AssignExpr>();
                assign && isMatrixSwizzle(stripParensOf(assign->lhs)) && assign->lhs->type &&
                assign->lhs->type->kind == TypeKind::Vector)
                return lowerMatrixSwizzleStore(assign);
            if (auto* call = stripParensOf(static_cast<ExprStmt*>(stmt)->expr)->as<CallExpr>())
                if (Type* t = typedByteAddressType(call, "Store")) return lowerTypedByteAddressStore(call, t);
            ir::Stmt* s = m_module->newStmt(StmtOp::Eval, loc);
            m_discardValue = true;
            s->expr = lowerExpr(static_cast<ExprStmt*>(stmt)->expr);
            return s;
        }
        case NodeKind::IfStmt: {
            auto* i = static_cast<IfStmt*>(stmt);
            if (i->binding) return lowerIfLet(i);
            ir::Stmt* s = m_module->newStmt(StmtOp::If, loc);
            s->expr = condition(i->condition);
            s->body = lowerStmt(i->thenStmt);
            if (i->elseStmt) s->elseBody = lowerStmt(i->elseStmt);
            return s;
        }
        case NodeKind::ForStmt: {
            auto* f = static_cast<ForStmt*>(stmt);
            ir::Stmt* s = m_module->newStmt(StmtOp::For, loc);
            s->loopHint = loopHintOf(*stmt);
            if (f->init) s->init = lowerStmt(f->init);
            if (f->condition) s->expr = condition(f->condition);
            if (f->step) {
                m_discardValue = true;
                s->step = lowerExpr(f->step);
            }
            s->body = lowerStmt(f->body);
            return s;
        }
        case NodeKind::WhileStmt: {
            auto* w = static_cast<WhileStmt*>(stmt);
            ir::Stmt* s = m_module->newStmt(StmtOp::While, loc);
            s->loopHint = loopHintOf(*stmt);
            s->expr = condition(w->condition);
            s->body = lowerStmt(w->body);
            return s;
        }
        case NodeKind::DoWhileStmt: {
            auto* d = static_cast<DoWhileStmt*>(stmt);
            ir::Stmt* s = m_module->newStmt(StmtOp::DoWhile, loc);
            s->loopHint = loopHintOf(*stmt);
            s->body = lowerStmt(d->body);
            s->expr = condition(d->condition);
            return s;
        }
        case NodeKind::SwitchStmt: {
            auto* sw = static_cast<SwitchStmt*>(stmt);
            ir::Stmt* s = m_module->newStmt(StmtOp::Switch, loc);
            ir::Expr* value = lowerExpr(sw->condition);
            if (value->type && value->type->kind == TypeKind::Enum) {
                // GLSL switches on int or uint: an enum's underlying integer (a bool enum's as an int).
                ScalarKind u = enumScalar(value->type);
                value = coerce(value, m_types.scalar(u == ScalarKind::UInt ? u : ScalarKind::Int));
            }
            s->expr = value;
            for (CaseStmt* c : sw->cases) {
                ir::Stmt* label = m_module->newStmt(StmtOp::Case, c->span.begin);
                label->isDefault = c->isDefault();
                if (!label->isDefault && !constantValue(c->value, label->caseValue))
                    unsupported(*c->value, "a case label that is not an integer constant", nullptr);
                s->children.push_back(label);
                for (Stmt* child : c->body) {
                    if (auto* d = child->as<DeclStmt>()) {
                        for (Decl* decl : d->decls) lowerLocalDecl(decl, s->children);
                        continue;
                    }
                    s->children.push_back(lowerStmt(child));
                }
            }
            return s;
        }
        case NodeKind::BreakStmt: return m_module->newStmt(StmtOp::Break, loc);
        case NodeKind::ContinueStmt: return m_module->newStmt(StmtOp::Continue, loc);
        case NodeKind::DiscardStmt: return m_module->newStmt(StmtOp::Discard, loc);
        case NodeKind::ReturnStmt: {
            auto* r = static_cast<ReturnStmt*>(stmt);
            ir::Stmt* s = m_module->newStmt(StmtOp::Return, loc);
            if (m_constructed) {
                s->expr = thisRef(loc);
            } else if (r->value) {
                s->expr = lowerInit(r->value, m_function->result);
            }
            return s;
        }
        case NodeKind::EmptyStmt: return m_module->newStmt(StmtOp::Block, loc);
        default: {
            unsupported(*stmt, std::string("the statement ") + std::string(nodeKindName(stmt->kind)), nullptr);
            return m_module->newStmt(StmtOp::Block, loc);
        }
    }
}

}  // namespace facet::compiler::lower
