// `T t;` and `T()` where T : IDefaultInitializable: Slang runs the default initializer of whatever type T is
// (a struct's `__init()`, its field defaults; zero for a builtin type). The lowering cannot know T, so it
// emits a Construct typed T without operands, and, once per module that has one, every struct's default
// value as a function (`S_default()`, generic over the struct's own parameters); specialization replaces
// the Construct with a call of the concrete struct's function or with the builtin type's zero
// (passes/Specialize.cpp).
#include "LowererImpl.h"

namespace facet::compiler::lower {

ir::Expr* Lowerer::genericDefault(Type* type, SourceLoc loc) {
    m_usesGenericDefaults = true;
    ir::Expr* e = m_module->newExpr(ExprOp::Construct, type, loc);
    e->index = ir::kDefaultOfTypeParameter;
    return e;
}

void Lowerer::buildDefaultInitializers() {
    if (!m_usesGenericDefaults) return;
    std::vector<std::pair<const Decl*, ir::StructDef*>> structs(m_module->structOf.begin(), m_module->structOf.end());
    for (auto [decl, def] : structs) {
        if (!def || !def->decl) continue;
        auto* structDecl = const_cast<StructDecl*>(def->decl);
        ir::Function* f = m_module->newFunction();
        f->name = "default";
        f->qualifiedName = def->name + ".default";
        f->owner = structDecl;
        f->generics = def->generics;
        std::vector<GenericArg> args;
        for (const ir::GenericParam& g : def->generics) {
            GenericArg a;
            if (g.isValue) a.value = IntVal::ofParam(static_cast<const GenericValueParamDecl*>(g.decl));
            else a.type = m_types.genericParam(const_cast<GenericTypeParamDecl*>(static_cast<const GenericTypeParamDecl*>(g.decl)));
            args.push_back(a);
        }
        Type* self = m_types.declType(TypeKind::Struct, structDecl, std::move(args));
        f->result = self;
        const SourceLoc loc = structDecl->span.begin;
        // The body is lowered as if inside the struct (its field defaults may name its parameters).
        ir::Function* saved = m_function;
        m_function = f;
        ir::Stmt* ret = m_module->newStmt(StmtOp::Return, loc);
        ret->expr = defaultValue(self, loc);
        m_function = saved;
        ir::Stmt* body = m_module->newStmt(StmtOp::Block, loc);
        body->children.push_back(ret);
        f->body = body;
        m_module->functions.push_back(f);
        m_module->defaultInitOf[decl] = f;
    }
}

}  // namespace facet::compiler::lower
