#pragma once
// Parsing a snippet in a test: the lexer's tokens, the parser, the printed AST and the diagnostics.
#include <string>
#include <vector>

#include "facet/compiler/Lexer.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/ast/Ast.h"

namespace facet::compiler::test {

struct Parsed {
    SourceManager sources;
    DiagnosticSink diagnostics;
    ast::AstContext context;
    std::vector<Token> tokens;
    ast::ModuleDecl* module = nullptr;

    explicit Parsed(std::string text, std::string path = "t.slang",
                    uint32_t maxDepth = Parser::kDefaultMaxNestingDepth) {
        FileId file = sources.addFile(std::move(path), std::move(text));
        tokens = Lexer(sources, file, diagnostics).lexAll();
        Parser parser(tokens, sources, diagnostics, context);
        parser.setMaxNestingDepth(maxDepth);
        module = parser.parseModule();
    }
    /// The module's AST with locations.
    std::string ast() const { return printAst(*module); }
    /// The module's members without locations (compact structural comparisons).
    std::string shape() const {
        ast::AstPrintOptions options;
        options.showLocations = false;
        std::string out;
        for (const ast::Decl* member : module->members) out += printAst(*member, options);
        return out;
    }
    std::string diags() const { return formatDiagnostics(sources, diagnostics); }
    std::vector<DiagCode> codes() const {
        std::vector<DiagCode> out;
        for (const Diagnostic& d : diagnostics.diagnostics()) out.push_back(d.code);
        return out;
    }
    template <typename T>
    T* member(size_t i) const {
        return i < module->members.size() ? module->members[uint32_t(i)]->as<T>() : nullptr;
    }
};

/// An expression as a compact S-expression: `(+ a (* b c))`, `(call f x)`, `(. v xyz)` (test-only, recursive).
inline std::string sexpr(const ast::Expr* e) {
    using namespace ast;
    if (!e) return "null";
    auto list = [](std::string head, ArenaSpan<Expr*> items) {
        for (const Expr* item : items) head += " " + sexpr(item);
        return head;
    };
    switch (e->kind) {
        case NodeKind::NameExpr:
            return std::string(e->as<NameExpr>()->name.text());
        case NodeKind::ThisExpr:
            return "this";
        case NodeKind::ThisTypeExpr:
            return "This";
        case NodeKind::IntLiteralExpr:
            return std::string(e->as<IntLiteralExpr>()->text);
        case NodeKind::FloatLiteralExpr:
            return std::string(e->as<FloatLiteralExpr>()->text);
        case NodeKind::BoolLiteralExpr:
            return e->as<BoolLiteralExpr>()->value ? "true" : "false";
        case NodeKind::StringLiteralExpr: {
            std::string out;
            for (std::string_view piece : e->as<StringLiteralExpr>()->pieces)
                out += (out.empty() ? "" : " ") + std::string(piece);
            return out;
        }
        case NodeKind::ParenExpr:
            return "(paren " + sexpr(e->as<ParenExpr>()->inner) + ")";
        case NodeKind::InitListExpr:
            return list("{init", e->as<InitListExpr>()->elements) + "}";
        case NodeKind::MemberExpr: {
            auto* m = e->as<MemberExpr>();
            return "(. " + sexpr(m->base) + " " + std::string(m->member.text()) + ")";
        }
        case NodeKind::StaticMemberExpr: {
            auto* m = e->as<StaticMemberExpr>();
            return "(:: " + sexpr(m->base) + " " + std::string(m->member.text()) + ")";
        }
        case NodeKind::IndexExpr: {
            auto* i = e->as<IndexExpr>();
            return "(index " + sexpr(i->base) + (i->index ? " " + sexpr(i->index) : "") + ")";
        }
        case NodeKind::CallExpr:
            return list("(call " + sexpr(e->as<CallExpr>()->callee), e->as<CallExpr>()->args) + ")";
        case NodeKind::GenericAppExpr:
            return list("(generic " + sexpr(e->as<GenericAppExpr>()->base), e->as<GenericAppExpr>()->args) + ")";
        case NodeKind::UnaryExpr: {
            auto* u = e->as<UnaryExpr>();
            return "(" + std::string(unaryOpSpelling(u->op)) + " " + sexpr(u->operand) + ")";
        }
        case NodeKind::BinaryExpr: {
            auto* b = e->as<BinaryExpr>();
            return "(" + std::string(binaryOpSpelling(b->op)) + " " + sexpr(b->lhs) + " " + sexpr(b->rhs) + ")";
        }
        case NodeKind::AssignExpr: {
            auto* a = e->as<AssignExpr>();
            return "(" + std::string(assignOpSpelling(a->op)) + " " + sexpr(a->lhs) + " " + sexpr(a->rhs) + ")";
        }
        case NodeKind::ConditionalExpr: {
            auto* c = e->as<ConditionalExpr>();
            return "(? " + sexpr(c->condition) + " " + sexpr(c->thenExpr) + " " + sexpr(c->elseExpr) + ")";
        }
        case NodeKind::CastExpr: {
            auto* c = e->as<CastExpr>();
            return "(cast " + sexpr(c->targetType) + " " + sexpr(c->operand) + ")";
        }
        case NodeKind::ArrayTypeExpr: {
            auto* a = e->as<ArrayTypeExpr>();
            return "(array " + sexpr(a->element) + (a->size ? " " + sexpr(a->size) : "") + ")";
        }
        case NodeKind::ErrorExpr:
            return "<error>";
        default:
            return "?";
    }
}

/// One expression parsed on its own, printed without locations.
struct ParsedExpr {
    SourceManager sources;
    DiagnosticSink diagnostics;
    ast::AstContext context;
    std::vector<Token> tokens;
    ast::Expr* expr = nullptr;

    explicit ParsedExpr(std::string text) {
        FileId file = sources.addFile("e.slang", std::move(text));
        tokens = Lexer(sources, file, diagnostics).lexAll();
        expr = Parser(tokens, sources, diagnostics, context).parseExpression();
    }
    std::string shape() const {
        ast::AstPrintOptions options;
        options.showLocations = false;
        return printAst(*expr, options);
    }
    std::string s() const { return sexpr(expr); }
    std::string diags() const { return formatDiagnostics(sources, diagnostics); }
};

/// The S-expression of an expression parsed alone; "<diagnostics>" is appended when there were any.
inline std::string sx(std::string text) {
    ParsedExpr p(std::move(text));
    return p.s() + (p.diagnostics.diagnostics().empty() ? "" : " <diagnostics>");
}

}  // namespace facet::compiler::test
