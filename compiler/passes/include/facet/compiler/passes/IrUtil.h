#pragma once
// Small helpers the target passes share: deep copies of expressions and functions inside one module, and the
// questions the passes ask about types (does a value hold resources, does it hold plain data).
#include <map>
#include <memory>

#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/sema/Type.h"

namespace facet::compiler::passes {

/// Resources are opaque bindings: textures, samplers, buffers, images, and ParameterBlock / ConstantBuffer.
bool isResourceType(const ir::Type* type);
/// A resource that is one binding by itself (not a ParameterBlock or ConstantBuffer, which hold data).
bool isLeafResource(const ir::Type* type);
/// True when a value of `type` holds a resource somewhere inside (a struct field, an array element).
bool holdsResources(const ir::Module& module, const ir::Type* type);
/// True when a value of `type` holds bytes of plain data (numbers, bools, enums), resources aside.
bool holdsData(const ir::Module& module, const ir::Type* type);
/// The fields of a concrete struct type in a specialized module (null when it has no instance).
const ir::StructDef* structOf(const ir::Module& module, const ir::Type* type);

/// Copies of IR trees inside one module. Locals are mapped through `locals` when present there (a cloned
/// function's own), and kept otherwise.
class IrCloner {
public:
    explicit IrCloner(ir::Module& module) : m_module(module) {}
    ir::Expr* expr(const ir::Expr* in);
    ir::Stmt* stmt(const ir::Stmt* in);
    std::map<const ir::Local*, ir::Local*> locals;

private:
    ir::Module& m_module;
};

/// A copy of `from` (parameters, locals, body) owned by `module`; not added to module.functions.
ir::Function* cloneFunction(ir::Module& module, const ir::Function& from);

/// A deep copy of a module (functions, globals, cbuffers, structs; witness tables are not copied: a
/// specialized module has none). `functionMap` receives old -> new functions.
std::unique_ptr<ir::Module> cloneModule(const ir::Module& from,
                                        std::map<const ir::Function*, ir::Function*>* functionMap = nullptr);

/// Where the target passes get the types they make (int for indices, uint3 for builtins, resource arrays):
/// a type already used in the module when there is one, so pointer equality with the module's own types
/// holds, otherwise from `fallback` (the checker's context when the caller has it, a private one otherwise).
class TypeSource {
public:
    TypeSource(const ir::Module& module, ast::TypeContext& fallback);
    ir::Type* scalar(ast::ScalarKind kind);
    ir::Type* vector(ast::ScalarKind kind, uint32_t size);
    ir::Type* array(ir::Type* element, uint32_t count);
    ir::Type* intType() { return scalar(ast::ScalarKind::Int); }
    ir::Type* voidType() { return m_fallback.voidType(); }

private:
    void note(ir::Type* t);
    std::vector<ir::Type*> m_known;
    ast::TypeContext& m_fallback;
};

/// Visits every expression of a statement tree, parents before operands.
template <class Visit>
void forEachExpr(ir::Expr* e, Visit&& visit) {
    if (!e) return;
    visit(e);
    for (ir::Expr* o : e->operands) forEachExpr(o, visit);
}
template <class Visit>
void forEachExpr(ir::Stmt* s, Visit&& visit) {
    if (!s) return;
    forEachExpr(s->expr, visit);
    forEachExpr(s->step, visit);
    forEachExpr(s->init, visit);
    forEachExpr(s->body, visit);
    forEachExpr(s->elseBody, visit);
    for (ir::Stmt* c : s->children) forEachExpr(c, visit);
}

}  // namespace facet::compiler::passes
