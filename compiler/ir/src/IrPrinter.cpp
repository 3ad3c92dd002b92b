#include "facet/compiler/ir/IrPrinter.h"

#include <cstdio>

namespace facet::compiler::ir {

namespace {

std::string typeText(const Type* type) { return type ? ast::typeName(type) : "<null>"; }

std::string genericArgsText(const std::vector<GenericArg>& args) {
    if (args.empty()) return "";
    std::string out = "<";
    for (size_t i = 0; i < args.size(); ++i) {
        if (i) out += ", ";
        if (args[i].type)
            out += typeText(args[i].type);
        else if (args[i].value.isConst())
            out += std::to_string(args[i].value.value);
        else if (args[i].value.param)
            out += std::string(args[i].value.param->name.text());
        else
            out += "?";
    }
    return out + ">";
}

std::string floatText(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    std::string text = buffer;
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
    return text;
}

const char* swizzleLetters = "xyzw";

class Printer {
public:
    explicit Printer(const Function* function) : m_function(function) {}

    std::string expr(const Expr& e) {
        switch (e.op) {
            case ExprOp::ConstInt:
                if (e.type && e.type->kind == ast::TypeKind::Scalar && e.type->scalar == ast::ScalarKind::Bool)
                    return e.intValue ? "true" : "false";
                return std::to_string(e.intValue) + ":" + typeText(e.type);
            case ExprOp::ConstFloat: return floatText(e.floatValue) + ":" + typeText(e.type);
            case ExprOp::ParamRef:
                return "%" + (m_function && e.index < m_function->params.size() ? m_function->params[e.index].name
                                                                                 : "param" + std::to_string(e.index));
            case ExprOp::LocalRef: return "$" + e.local->name + "." + std::to_string(e.local->id);
            case ExprOp::GlobalRef: return "@" + e.global->name;
            case ExprOp::GenericValue: return "(generic_value " + std::string(e.decl->name.text()) + ")";
            case ExprOp::Field: return "(field " + std::string(e.name) + " " + expr(*e.operands[0]) + ")";
            case ExprOp::Swizzle: {
                std::string letters;
                for (uint32_t i = 0; i < e.index; ++i) letters += swizzleLetters[e.swizzle[i] & 3];
                return "(swizzle " + letters + " " + expr(*e.operands[0]) + ")";
            }
            case ExprOp::Unary: return form(std::string(ast::unaryOpSpelling(e.unaryOp)), e);
            case ExprOp::Binary: return form(std::string(ast::binaryOpSpelling(e.binaryOp)), e);
            case ExprOp::Assign: return form(std::string(ast::assignOpSpelling(e.assignOp)), e);
            case ExprOp::IncDec: return form(std::string(ast::unaryOpSpelling(e.unaryOp)), e);
            case ExprOp::Convert:
            case ExprOp::Splat:
            case ExprOp::Construct: return form(std::string(exprOpName(e.op)) + " " + typeText(e.type), e);
            case ExprOp::Call:
                return form("call @" + e.callee->qualifiedName + genericArgsText(e.genericArgs), e);
            case ExprOp::WitnessCall:
                return form("witness_call " + std::string(e.iface->name.text()) + "." +
                                std::string(e.decl->name.text()) + genericArgsText(e.genericArgs) + " on " +
                                typeText(e.subject),
                            e);
            case ExprOp::Intrinsic: return form(std::string(e.name), e);
            case ExprOp::ResourceCall: return form("." + std::string(e.name), e);
            default: return form(exprOpName(e.op), e);
        }
    }

    void stmt(const Stmt& s, int depth, std::string& out) {
        const std::string pad(size_t(depth) * 2, ' ');
        switch (s.op) {
            case StmtOp::Block:
                out += pad + "{\n";
                for (const Stmt* child : s.children) stmt(*child, depth + 1, out);
                out += pad + "}\n";
                return;
            case StmtOp::Eval: out += pad + expr(*s.expr) + "\n"; return;
            case StmtOp::Var:
                out += pad + "var $" + s.local->name + "." + std::to_string(s.local->id) + " : " +
                       typeText(s.local->type) + (s.expr ? " = " + expr(*s.expr) : "") + "\n";
                return;
            case StmtOp::If:
                out += pad + "if " + expr(*s.expr) + "\n";
                stmt(*s.body, depth + 1, out);
                if (s.elseBody) {
                    out += pad + "else\n";
                    stmt(*s.elseBody, depth + 1, out);
                }
                return;
            case StmtOp::For:
                out += pad + "for" + hint(s) + "\n";
                if (s.init) stmt(*s.init, depth + 2, out);
                out += pad + "  cond " + (s.expr ? expr(*s.expr) : "-") + "\n";
                out += pad + "  step " + (s.step ? expr(*s.step) : "-") + "\n";
                stmt(*s.body, depth + 1, out);
                return;
            case StmtOp::While:
                out += pad + "while" + hint(s) + " " + expr(*s.expr) + "\n";
                stmt(*s.body, depth + 1, out);
                return;
            case StmtOp::DoWhile:
                out += pad + "do" + hint(s) + "\n";
                stmt(*s.body, depth + 1, out);
                out += pad + "while " + expr(*s.expr) + "\n";
                return;
            case StmtOp::Switch:
                out += pad + "switch " + expr(*s.expr) + "\n";
                for (const Stmt* child : s.children) stmt(*child, child->op == StmtOp::Case ? depth + 1 : depth + 2, out);
                return;
            case StmtOp::Case:
                out += pad + (s.isDefault ? std::string("default:") : "case " + std::to_string(s.caseValue) + ":") + "\n";
                return;
            case StmtOp::Return: out += pad + "return" + (s.expr ? " " + expr(*s.expr) : "") + "\n"; return;
            default: out += pad + stmtOpName(s.op) + "\n"; return;
        }
    }

private:
    static std::string hint(const Stmt& s) {
        return s.loopHint == LoopHint::Unroll ? " [unroll]" : s.loopHint == LoopHint::Loop ? " [loop]" : "";
    }

    std::string form(const std::string& head, const Expr& e) {
        std::string out = "(" + head;
        for (const Expr* operand : e.operands) out += " " + expr(*operand);
        return out + ")";
    }

    const Function* m_function;
};

std::string genericsText(const std::vector<GenericParam>& generics) {
    if (generics.empty()) return "";
    std::string out = "<";
    for (size_t i = 0; i < generics.size(); ++i) {
        if (i) out += ", ";
        out += (generics[i].isValue ? "let " : "") + std::string(generics[i].decl->name.text());
        for (size_t b = 0; b < generics[i].bounds.size(); ++b)
            out += (b ? " & " : " : ") + std::string(generics[i].bounds[b]->name.text());
    }
    return out + ">";
}

const char* directionText(ParamDirection d) {
    return d == ParamDirection::Out ? "out " : d == ParamDirection::InOut ? "inout " : "";
}

}  // namespace

std::string printExpr(const Expr& expr, const Function* function) { return Printer(function).expr(expr); }

std::string printFunction(const Function& f) {
    std::string out;
    if (f.stage) {
        out += std::string("[") + shaderStageName(*f.stage);
        if (*f.stage == Stage::Compute)
            out += " " + std::to_string(f.numThreads[0]) + "x" + std::to_string(f.numThreads[1]) + "x" +
                   std::to_string(f.numThreads[2]);
        out += "]\n";
    }
    out += "func @" + f.qualifiedName + genericsText(f.generics) + "(";
    for (size_t i = 0; i < f.params.size(); ++i) {
        const Param& p = f.params[i];
        if (i) out += ", ";
        out += std::string(directionText(p.direction)) + (p.isUniform ? "uniform " : "") + "%" + p.name + " : " +
               typeText(p.type) + (p.semantic.empty() ? "" : " : " + p.semantic.name);
    }
    out += ") -> " + typeText(f.result) + (f.resultSemantic.empty() ? "" : " : " + f.resultSemantic.name);
    if (f.isMutating) out += " mutating";
    out += "\n";
    if (f.body) Printer(&f).stmt(*f.body, 0, out);
    return out;
}

std::string printModule(const Module& module) {
    std::string out;
    for (const StructDef* s : module.structs) {
        out += "struct " + s->name + genericsText(s->generics) + " {\n";
        for (const Field& field : s->fields)
            out += "  " + field.name + " : " + typeText(field.type) +
                   (field.semantic.empty() ? "" : " : " + field.semantic.name) + "\n";
        out += "}\n";
    }
    for (const WitnessTable* table : module.witnessTables) {
        // A struct's own conformances by its name; an extension's by the type pattern it applies to.
        const bool byStruct = table->conformer->is<ast::StructDecl>() || !table->pattern;
        out += "witness " + (byStruct ? std::string(table->conformer->name.text()) : "extension " + typeText(table->pattern)) +
               " : " + std::string(table->iface->name.text()) + " {\n";
        // Entries in the order of the interface's requirements, so the text is stable.
        for (const ast::Decl* member : table->iface->members) {
            auto it = table->entries.find(member);
            if (it == table->entries.end()) continue;
            out += "  " + std::string(member->name.text()) + " = " +
                   (it->second.function ? "@" + it->second.function->qualifiedName
                                         : it->second.value ? "@" + it->second.value->name
                                                            : typeText(it->second.type)) + "\n";
        }
        out += "}\n";
    }
    for (const UniformGroup* g : module.groups) {
        out += "cbuffer " + g->name + " {";
        for (const Global* m : g->members) out += " @" + m->name;
        out += " }\n";
    }
    for (const Global* g : module.globals) {
        out += std::string(globalKindName(g->kind)) + " @" + g->name + " : " + typeText(g->type);
        if (g->init) out += " = " + printExpr(*g->init, nullptr);
        out += "\n";
    }
    for (const Function* f : module.functions) out += "\n" + printFunction(*f);
    return out;
}

}  // namespace facet::compiler::ir
