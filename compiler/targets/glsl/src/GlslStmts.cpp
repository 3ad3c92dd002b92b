// Functions and statements. Statement structure is kept as written (the IR is structured), with braces
// around every body so that nesting reads the same as the source.
#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

std::string pad(int indent) { return std::string(size_t(indent) * 4, ' '); }

}  // namespace

std::string GlslWriter::functionDecl(const ir::Function& f) {
    m_function = &f;
    NameTable scope = m_names;  // locals and parameters must not hide a global or a function
    m_paramNames.clear();
    m_localNames.clear();
    SourceLoc at = f.decl ? f.decl->span.begin : SourceLoc{};
    std::string out = "\n" + typeName(f.result, at) + " " + m_functionNames[&f] + "(";
    for (size_t i = 0; i < f.params.size(); ++i) {
        const ir::Param& p = f.params[i];
        m_paramNames.push_back(scope.unique(p.isThis || p.name == "this" ? "self" : p.name));
        const char* direction = p.direction == ir::ParamDirection::Out     ? "out "
                                : p.direction == ir::ParamDirection::InOut ? "inout "
                                                                           : "";
        out += (i ? ", " : "") + std::string(direction) + typeName(p.type, at) + " " + m_paramNames.back();
    }
    for (const ir::Local* l : f.locals) m_localNames[l] = scope.unique(l->name == "this" ? "self" : l->name);
    out += ")\n";
    if (!f.body) return internalError(at, "function '" + f.qualifiedName + "' has no body"), out;
    if (f.body->op == StmtOp::Block && f.body->children.empty()) {
        out += "{\n}\n";  // an empty body is still a definition (stmt() drops empty blocks)
    } else if (f.body->op == StmtOp::Block) {
        stmt(f.body, 0, out);
    } else {
        out += "{\n";
        stmt(f.body, 1, out);
        out += "}\n";
    }
    m_function = nullptr;
    return out;
}

void GlslWriter::stmt(const ir::Stmt* s, int indent, std::string& out) {
    if (!s) return;
    const std::string p = pad(indent);
    // A body as `{ ... }` opened on the current line; the closing brace ends without a newline.
    auto body = [&](const ir::Stmt* b) {
        out += "{\n";
        if (b && b->op == StmtOp::Block)
            for (const ir::Stmt* c : b->children) stmt(c, indent + 1, out);
        else
            stmt(b, indent + 1, out);
        out += p + "}";
    };
    if (s->op != StmtOp::Block) lineDirective(s->loc, out);
    switch (s->op) {
        case StmtOp::Block:
            if (s->children.empty()) return;  // what a pass emptied (an aliased resource local)
            out += p;
            body(s);
            out += "\n";
            return;
        case StmtOp::Eval: {
            std::string statements = statementIntrinsic(s->expr);
            if (statements.empty()) statements = expr(s->expr);
            // A barrier is several GLSL statements: one line each.
            for (size_t at = 0, next; at != std::string::npos; at = next == std::string::npos ? next : next + 2) {
                next = statements.find("; ", at);
                out += p + statements.substr(at, next == std::string::npos ? std::string::npos : next - at) + ";\n";
            }
            return;
        }
        case StmtOp::Var: {
            SourceLoc at = s->loc;
            out += p + typeName(s->local->type, at) + " " + m_localNames[s->local];
            if (s->expr) out += " = " + expr(s->expr);
            out += ";\n";
            return;
        }
        case StmtOp::If:
            out += p + "if (" + expr(s->expr) + ") ";
            body(s->body);
            if (s->elseBody) {
                out += " else ";
                if (s->elseBody->op == StmtOp::If) {  // else if: keep the chain flat
                    std::string chained;
                    stmt(s->elseBody, indent, chained);
                    out += chained.substr(p.size());
                    return;
                }
                body(s->elseBody);
            }
            out += "\n";
            return;
        case StmtOp::For: {
            const ir::Stmt* init = s->init;
            if (init && init->op == StmtOp::Block && init->children.size() == 1) init = init->children[0];
            std::string initText;
            if (init && init->op == StmtOp::Var) {
                initText = typeName(init->local->type, init->loc) + " " + m_localNames[init->local] +
                           (init->expr ? " = " + expr(init->expr) : std::string());
            } else if (init && init->op == StmtOp::Eval) {
                initText = expr(init->expr);
            } else if (init) {
                // Several declarations: they go before the loop, in a block of their own.
                out += p + "{\n";
                stmt(init, indent + 1, out);
                ir::Stmt copy = *s;
                copy.init = nullptr;
                stmt(&copy, indent + 1, out);
                out += p + "}\n";
                return;
            }
            // [unroll] reaches SPIR-V as the loop's Unroll control (glslang's [[unroll]]), so the driver unrolls
            // it and indices into by-value arrays become constants. GL's GLSL has no portable spelling; its
            // drivers unroll small constant loops themselves.
            std::string hint;
            if (vulkan() && s->loopHint == ir::LoopHint::Unroll) {
                needExtension("GL_EXT_control_flow_attributes");
                hint = "[[unroll]] ";
            }
            out += p + hint + "for (" + initText + "; " + (s->expr ? expr(s->expr) : std::string()) + "; " +
                   (s->step ? expr(s->step) : std::string()) + ") ";
            body(s->body);
            out += "\n";
            return;
        }
        case StmtOp::While:
            out += p + "while (" + expr(s->expr) + ") ";
            body(s->body);
            out += "\n";
            return;
        case StmtOp::DoWhile:
            out += p + "do ";
            body(s->body);
            out += " while (" + expr(s->expr) + ");\n";
            return;
        case StmtOp::Switch: {
            // Case labels have the switch value's type: a uint switch takes `5u` (and values past 2^31).
            const bool unsignedSwitch = s->expr->type && s->expr->type->kind == TypeKind::Scalar &&
                                        s->expr->type->scalar == ScalarKind::UInt;
            auto label = [&](int64_t v) {
                return unsignedSwitch ? std::to_string(uint32_t(v)) + "u" : std::to_string(v);
            };
            out += p + "switch (" + expr(s->expr) + ") {\n";
            for (const ir::Stmt* c : s->children) {
                if (c->op == StmtOp::Case)
                    out += pad(indent + 1) + (c->isDefault ? std::string("default:") : "case " + label(c->caseValue) + ":") +
                           "\n";
                else
                    stmt(c, indent + 2, out);
            }
            // GLSL wants a statement after the last label.
            if (!s->children.empty() && s->children.back()->op == StmtOp::Case) out += pad(indent + 2) + "break;\n";
            out += p + "}\n";
            return;
        }
        case StmtOp::Case:
            out += p + "case " + std::to_string(s->caseValue) + ":\n";
            return;
        case StmtOp::Break:
            out += p + "break;\n";
            return;
        case StmtOp::Continue:
            out += p + "continue;\n";
            return;
        case StmtOp::Discard:
            out += p + "discard;\n";
            return;
        case StmtOp::Return:
            out += p + "return" + (s->expr ? " " + expr(s->expr) : std::string()) + ";\n";
            return;
    }
}

}  // namespace facet::compiler::targets
