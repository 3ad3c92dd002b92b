#include "facet/compiler/ir/IrValidator.h"

#include <set>

#include "facet/compiler/ir/IrPrinter.h"

namespace facet::compiler::ir {

namespace {

using ast::TypeKind;

bool isBoolShape(const Type* t) {
    return t && (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector) && t->scalar == ast::ScalarKind::Bool;
}

/// True when the type still depends on a generic parameter somewhere inside it.
bool isSymbolic(const Type* t, int depth = 0) {
    if (!t || depth > 64) return false;
    switch (t->kind) {
        case TypeKind::GenericParam:
        case TypeKind::Associated:
        case TypeKind::This: return true;
        case TypeKind::Vector:
        case TypeKind::Matrix: return t->hasSymbolicDims();
        case TypeKind::Array: return t->count.isSymbolic() || isSymbolic(t->element, depth + 1);
        case TypeKind::Resource: return isSymbolic(t->element, depth + 1);
        case TypeKind::Struct:
            for (const GenericArg& a : t->args)
                if ((a.type && isSymbolic(a.type, depth + 1)) || a.value.isSymbolic()) return true;
            return false;
        default: return false;
    }
}

class Validator {
public:
    Validator(const Module& module, const ValidateOptions& options) : m_module(module), m_options(options) {}

    std::vector<std::string> run() {
        for (const Function* f : m_module.functions) function(*f);
        for (const Global* g : m_module.globals) {
            if (!g->type) problem("global @" + g->name + " has no type");
            if (m_options.requireSpecialized && isSymbolic(g->type)) problem("global @" + g->name + " is still generic");
        }
        return std::move(m_problems);
    }

private:
    void problem(std::string message) {
        m_problems.push_back((m_function ? "@" + m_function->qualifiedName + ": " : std::string()) + message);
    }
    void problemAt(const Expr& e, const std::string& message) {
        problem(message + " in " + printExpr(e, m_function));
    }

    void function(const Function& f) {
        m_function = &f;
        m_locals.clear();
        for (const Local* l : f.locals) m_locals.insert(l);
        if (!f.result) problem("no result type");
        if (m_options.requireSpecialized && !f.generics.empty()) problem("still has generic parameters");
        for (const Param& p : f.params) {
            if (!p.type) problem("parameter %" + p.name + " has no type");
            else if (m_options.requireSpecialized && isSymbolic(p.type)) problem("parameter %" + p.name + " is still generic");
        }
        if (f.body) stmt(*f.body, 0, 0);
        m_function = nullptr;
    }

    void stmt(const Stmt& s, int loops, int switches) {
        auto condition = [&](const Expr* e) {
            if (!e) return;
            expr(*e);
            if (!(e->type && e->type->kind == TypeKind::Scalar && e->type->scalar == ast::ScalarKind::Bool))
                problemAt(*e, "a condition must be a bool scalar");
        };
        switch (s.op) {
            case StmtOp::Block:
                for (const Stmt* c : s.children) stmt(*c, loops, switches);
                break;
            case StmtOp::Eval:
                if (!s.expr) problem("eval without an expression");
                else expr(*s.expr);
                break;
            case StmtOp::Var:
                if (!s.local || !m_locals.count(s.local)) {
                    problem("var of a local that is not the function's");
                    break;
                }
                if (s.expr) {
                    expr(*s.expr);
                    if (s.expr->type != s.local->type) problemAt(*s.expr, "initializer type differs from $" + s.local->name);
                }
                break;
            case StmtOp::If:
                condition(s.expr);
                if (s.body) stmt(*s.body, loops, switches);
                if (s.elseBody) stmt(*s.elseBody, loops, switches);
                break;
            case StmtOp::For:
                if (s.init) stmt(*s.init, loops, switches);
                condition(s.expr);
                if (s.step) expr(*s.step);
                stmt(*s.body, loops + 1, switches);
                break;
            case StmtOp::While:
            case StmtOp::DoWhile:
                condition(s.expr);
                stmt(*s.body, loops + 1, switches);
                break;
            case StmtOp::Switch:
                if (s.expr) expr(*s.expr);
                if (s.expr && !(s.expr->type && s.expr->type->kind == TypeKind::Scalar &&
                                ast::isIntegerScalar(s.expr->type->scalar)))
                    problemAt(*s.expr, "a switch needs an integer scalar");
                if (!s.children.empty() && s.children.front()->op != StmtOp::Case) problem("switch body starts without a case");
                for (const Stmt* c : s.children) stmt(*c, loops, switches + 1);
                break;
            case StmtOp::Case:
                if (switches == 0) problem("case outside a switch");
                break;
            case StmtOp::Break:
                if (loops == 0 && switches == 0) problem("break outside a loop or switch");
                break;
            case StmtOp::Continue:
                if (loops == 0) problem("continue outside a loop");
                break;
            case StmtOp::Return:
                if (s.expr) {
                    expr(*s.expr);
                    if (s.expr->type != m_function->result) problemAt(*s.expr, "return value type differs from the result type");
                } else if (m_function->result && m_function->result->kind != TypeKind::Void) {
                    problem("return without a value in a non-void function");
                }
                break;
            case StmtOp::Discard: break;
        }
    }

    bool isLValue(const Expr& e) {
        switch (e.op) {
            case ExprOp::ParamRef:
            case ExprOp::LocalRef: return true;
            case ExprOp::GlobalRef: return e.global->kind != GlobalKind::StaticConst;
            case ExprOp::Field:
            case ExprOp::Index:
            case ExprOp::Swizzle:
            case ExprOp::Deref: return isLValue(*e.operands[0]);
            default: return false;
        }
    }

    void operands(const Expr& e, size_t count) {
        if (e.operands.size() != count)
            problemAt(e, std::string(exprOpName(e.op)) + " needs " + std::to_string(count) + " operands, has " +
                             std::to_string(e.operands.size()));
    }

    void expr(const Expr& e) {
        if (!e.type || e.type->isError()) {
            problemAt(e, "expression without a type");
            return;
        }
        if (m_options.requireSpecialized &&
            (isSymbolic(e.type) || e.op == ExprOp::WitnessCall || e.op == ExprOp::GenericValue))
            problemAt(e, "still generic after specialization");
        for (const Expr* o : e.operands) {
            if (!o) {
                problemAt(e, "null operand");
                return;
            }
            expr(*o);
        }
        switch (e.op) {
            case ExprOp::ParamRef:
                if (e.index >= m_function->params.size()) problemAt(e, "parameter index out of range");
                else if (m_function->params[e.index].type != e.type) problemAt(e, "parameter reference of another type");
                break;
            case ExprOp::LocalRef:
                if (!m_locals.count(e.local)) problemAt(e, "local of another function");
                else if (e.local->type != e.type) problemAt(e, "local reference of another type");
                break;
            case ExprOp::GlobalRef:
                if (!e.global) problemAt(e, "global reference without a global");
                break;
            case ExprOp::Field:
            case ExprOp::Swizzle:
            case ExprOp::Deref:
            case ExprOp::Unary:
            case ExprOp::Convert:
            case ExprOp::Splat:
            case ExprOp::IncDec: operands(e, 1); break;
            case ExprOp::Index:
            case ExprOp::Comma: operands(e, 2); break;
            case ExprOp::Select: operands(e, 3); break;
            case ExprOp::Binary: binary(e); break;
            case ExprOp::Assign:
                operands(e, 2);
                if (e.operands.size() == 2) {
                    if (!isLValue(*e.operands[0])) problemAt(e, "assignment to something that is not an l-value");
                    if (e.assignOp == ast::AssignOp::Assign && e.operands[0]->type != e.operands[1]->type)
                        problemAt(e, "assignment of another type");
                }
                break;
            case ExprOp::Call:
                if (!e.callee) {
                    problemAt(e, "call without a callee");
                } else if (e.operands.size() != e.callee->params.size()) {
                    problemAt(e, "call with " + std::to_string(e.operands.size()) + " arguments to a function of " +
                                     std::to_string(e.callee->params.size()));
                } else if (e.genericArgs.size() != e.callee->generics.size()) {
                    problemAt(e, "call with the wrong number of generic arguments");
                } else if (e.genericArgs.empty()) {
                    for (size_t i = 0; i < e.operands.size(); ++i) {
                        if (e.operands[i]->type != e.callee->params[i].type) problemAt(e, "argument " + std::to_string(i) + " of another type");
                        if (e.callee->params[i].direction != ParamDirection::In && !isLValue(*e.operands[i]))
                            problemAt(e, "out argument " + std::to_string(i) + " is not an l-value");
                    }
                }
                break;
            case ExprOp::WitnessCall:
                if (!e.decl || !e.iface || !e.subject) problemAt(e, "witness call without its requirement");
                break;
            default: break;
        }
        if (e.op == ExprOp::Splat && !e.operands.empty() && e.operands[0]->type->kind != TypeKind::Scalar)
            problemAt(e, "splat of a non-scalar");
    }

    void binary(const Expr& e) {
        operands(e, 2);
        if (e.operands.size() != 2) return;
        const Type* a = e.operands[0]->type;
        const Type* b = e.operands[1]->type;
        using Op = ast::BinaryOp;
        switch (e.binaryOp) {
            case Op::Shl:
            case Op::Shr:
            case Op::Comma: return;
            case Op::LogicalAnd:
            case Op::LogicalOr:
                if (!isBoolShape(a) || !isBoolShape(b)) problemAt(e, "logical operator on non-bool operands");
                return;
            case Op::Less:
            case Op::Greater:
            case Op::LessEqual:
            case Op::GreaterEqual:
            case Op::Equal:
            case Op::NotEqual:
                if (a != b) problemAt(e, "comparison of different types");
                if (!isBoolShape(e.type)) problemAt(e, "comparison without a bool result");
                return;
            default:
                if (a != b || a != e.type) problemAt(e, "arithmetic on operands of different types");
                return;
        }
    }

    const Module& m_module;
    ValidateOptions m_options;
    const Function* m_function = nullptr;
    std::set<const Local*> m_locals;
    std::vector<std::string> m_problems;
};

}  // namespace

std::vector<std::string> validateModule(const Module& module, const ValidateOptions& options) {
    return Validator(module, options).run();
}

}  // namespace facet::compiler::ir
