#pragma once
// Parses and checks a source text for the checker's tests; keeps everything alive for inspection.
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <memory>
#include <string>

#include "facet/compiler/Lexer.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/ast/AstWalk.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler::testing {

struct Checked {
    SourceManager sources;
    DiagnosticSink sink;
    ast::AstContext context;
    std::vector<Token> tokens;
    ast::ModuleDecl* module = nullptr;
    std::unique_ptr<SemanticChecker> checker;
    std::deque<std::vector<Token>> moduleTokens;  // of the imported modules, alive as long as their ASTs
    int loads = 0;                                // how many times the loader was asked for a module
    std::string diagnostics() const { return formatDiagnostics(sources, sink); }
    /// Expressions the checker left without a type (it must type every one), and how many there are in all.
    size_t untypedExprs(size_t* total = nullptr) const {
        size_t untyped = 0, all = 0;
        ast::walkPreorder(*module, [&](const ast::Node& n) {
            if (auto* e = n.as<ast::Expr>()) {
                ++all;
                if (e->type == nullptr) {
                    ++untyped;
                    if (std::getenv("FACET_SEMA_DEBUG"))
                        fprintf(stderr, "untyped %s at %u:%u\n", std::string(ast::nodeKindName(e->kind)).c_str(), e->line, e->column);
                }
            }
        });
        if (total) *total = all;
        return untyped;
    }
    /// The codes reported, in order ("E0301 E0304").
    std::string codes() const {
        std::string out;
        for (const Diagnostic& d : sink.diagnostics()) out += (out.empty() ? "" : " ") + diagCodeName(d.code);
        return out;
    }
};

/// Importable modules for a test: import name (or, for `__include`, the path as written) -> (path shown in
/// messages, source text).
using ModuleSources = std::map<std::string, std::pair<std::string, std::string>>;

inline std::unique_ptr<Checked> checkSource(const std::string& source, const std::string& path = "test.slang",
                                            const ModuleSources& modules = {}) {
    auto c = std::make_unique<Checked>();
    FileId file = c->sources.addFile(path, source);
    c->tokens = Lexer(c->sources, file, c->sink).lexAll();
    c->module = Parser(c->tokens, c->sources, c->sink, c->context).parseModule();
    c->checker = std::make_unique<SemanticChecker>(c->context, c->sources, c->sink);
    Checked* raw = c.get();
    c->checker->setModuleLoader([raw, modules](std::string_view name) -> ast::ModuleDecl* {
        auto it = modules.find(std::string(name));
        if (it == modules.end()) return nullptr;
        ++raw->loads;
        FileId id = raw->sources.addFile(it->second.first, it->second.second);
        raw->moduleTokens.push_back(Lexer(raw->sources, id, raw->sink).lexAll());
        return Parser(raw->moduleTokens.back(), raw->sources, raw->sink, raw->context).parseModule();
    });
    // `__include "part.slang";` finds the entry whose key is the path as written.
    c->checker->setIncludeLoader([raw, modules](std::string_view path, SourceLoc) -> ast::ModuleDecl* {
        auto it = modules.find(std::string(path));
        if (it == modules.end()) return nullptr;
        ++raw->loads;
        FileId id = raw->sources.addFile(it->second.first, it->second.second);
        raw->moduleTokens.push_back(Lexer(raw->sources, id, raw->sink).lexAll());
        return Parser(raw->moduleTokens.back(), raw->sources, raw->sink, raw->context).parseModule();
    });
    c->checker->checkModule(*c->module);
    return c;
}

}  // namespace facet::compiler::testing
