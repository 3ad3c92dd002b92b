#include "facet/compiler/ir/Ir.h"

namespace facet::compiler::ir {

const char* exprOpName(ExprOp op) {
    switch (op) {
        case ExprOp::ConstInt: return "const";
        case ExprOp::ConstFloat: return "const";
        case ExprOp::ParamRef: return "param";
        case ExprOp::LocalRef: return "local";
        case ExprOp::GlobalRef: return "global";
        case ExprOp::GenericValue: return "generic_value";
        case ExprOp::Field: return "field";
        case ExprOp::Index: return "index";
        case ExprOp::Swizzle: return "swizzle";
        case ExprOp::Deref: return "deref";
        case ExprOp::Unary: return "unary";
        case ExprOp::Binary: return "binary";
        case ExprOp::Select: return "select";
        case ExprOp::Convert: return "convert";
        case ExprOp::Splat: return "splat";
        case ExprOp::Construct: return "construct";
        case ExprOp::Call: return "call";
        case ExprOp::WitnessCall: return "witness_call";
        case ExprOp::Intrinsic: return "intrinsic";
        case ExprOp::ResourceCall: return "resource_call";
        case ExprOp::Assign: return "assign";
        case ExprOp::IncDec: return "incdec";
        case ExprOp::Comma: return "comma";
    }
    return "?";
}

const char* stmtOpName(StmtOp op) {
    switch (op) {
        case StmtOp::Block: return "block";
        case StmtOp::Eval: return "eval";
        case StmtOp::Var: return "var";
        case StmtOp::If: return "if";
        case StmtOp::For: return "for";
        case StmtOp::While: return "while";
        case StmtOp::DoWhile: return "do";
        case StmtOp::Switch: return "switch";
        case StmtOp::Case: return "case";
        case StmtOp::Break: return "break";
        case StmtOp::Continue: return "continue";
        case StmtOp::Return: return "return";
        case StmtOp::Discard: return "discard";
    }
    return "?";
}

const char* globalKindName(GlobalKind kind) {
    switch (kind) {
        case GlobalKind::Uniform: return "uniform";
        case GlobalKind::CBufferMember: return "cbuffer";
        case GlobalKind::StaticConst: return "static_const";
        case GlobalKind::Static: return "static";
        case GlobalKind::Groupshared: return "groupshared";
    }
    return "?";
}

Expr* Module::newExpr(ExprOp op, Type* type, SourceLoc loc) {
    Expr& e = m_exprs.emplace_back();
    e.op = op;
    e.type = type;
    e.loc = loc;
    return &e;
}

Stmt* Module::newStmt(StmtOp op, SourceLoc loc) {
    Stmt& s = m_stmts.emplace_back();
    s.op = op;
    s.loc = loc;
    return &s;
}

Local* Module::newLocal(Function& function, std::string name, Type* type, const ast::Decl* decl) {
    Local& l = m_locals.emplace_back();
    l.name = std::move(name);
    l.type = type;
    l.decl = decl;
    l.id = uint32_t(function.locals.size());
    function.locals.push_back(&l);
    return &l;
}

Function* Module::newFunction() { return &m_functions.emplace_back(); }
Global* Module::newGlobal() { return &m_globals.emplace_back(); }
UniformGroup* Module::newGroup() { return &m_groups.emplace_back(); }
StructDef* Module::newStruct() { return &m_structs.emplace_back(); }
WitnessTable* Module::newWitnessTable() { return &m_tables.emplace_back(); }

const WitnessTable* Module::findWitnessTable(const ast::Decl* conformer, const ast::InterfaceDecl* iface,
                                             const std::vector<GenericArg>& ifaceArgs) const {
    for (const WitnessTable* table : witnessTables)
        if (table->conformer == conformer && table->iface == iface && table->ifaceArgs == ifaceArgs) return table;
    return nullptr;
}

Function* Module::findFunction(std::string_view name) const {
    Function* found = nullptr;
    for (Function* f : functions) {
        if (f->name != name && f->qualifiedName != name) continue;
        if (found) return nullptr;
        found = f;
    }
    return found;
}

}  // namespace facet::compiler::ir
