// #define and #undef. A definition is checked whole before it takes effect; one with an error defines nothing.
// A redefinition is silent when it is the same definition (C's rule: same kind, parameters, and body tokens
// with the same white-space separation) and otherwise a warning, E0114, after which the new body wins: this
// is what DXC and Slang do, and what users porting HLSL expect. Changing a builtin macro (__LINE__, __FILE__,
// __COUNTER__) is a warning too, and also takes effect.
#include "PreprocessorImpl.h"

namespace facet::compiler {

namespace {

bool sameDefinition(const pp::Macro& a, const pp::Macro& b) {
    if (a.functionLike != b.functionLike || a.variadic != b.variadic || a.params != b.params ||
        a.body.size() != b.body.size())
        return false;
    for (size_t i = 0; i < a.body.size(); ++i) {
        const Token& x = a.body[i];
        const Token& y = b.body[i];
        if (x.kind != y.kind || x.text != y.text) return false;
        if (i > 0 && ((x.flags & pp::kSpaceFlags) != 0) != ((y.flags & pp::kSpaceFlags) != 0)) return false;
    }
    return true;
}

}  // namespace

void Preprocessor::Impl::defineBuiltin(std::string_view name, pp::Builtin kind) {
    pp::Macro macro;
    macro.name = name;
    macro.builtin = kind;
    macroArena.push_back(std::move(macro));
    macros[name] = &macroArena.back();
}

void Preprocessor::Impl::defineMacro(pp::Macro macro) {
    auto found = macros.find(macro.name);
    if (found != macros.end()) {
        const pp::Macro& old = *found->second;
        if (old.builtin != pp::Builtin::None) {
            diagnostics.report(DiagCode::BuiltinMacroRedefined, SourceSpan{macro.nameLoc, uint32_t(macro.name.size())},
                               "redefining the builtin macro '" + std::string(macro.name) + "'");
        } else if (!sameDefinition(old, macro)) {
            diagnostics
                .report(DiagCode::MacroRedefined, SourceSpan{macro.nameLoc, uint32_t(macro.name.size())},
                        "macro '" + std::string(macro.name) + "' redefined with a different body")
                .note(SourceSpan{old.nameLoc, uint32_t(old.name.size())}, "the previous definition is here");
        }
    }
    macroArena.push_back(std::move(macro));
    macros[macroArena.back().name] = &macroArena.back();
}

void Preprocessor::Impl::handleDefine(pp::FileState& file, const Token& directive) {
    readLine(file, line);
    if (line.empty()) {
        diagnostics.report(DiagCode::InvalidMacroName, directive.span(), "macro name missing after #define");
        return;
    }
    const Token& nameToken = line[0];
    if (nameToken.kind != TokenKind::Identifier) {
        diagnostics.report(DiagCode::InvalidMacroName, nameToken.span(),
                           "macro name must be an identifier, found " + pp::quoted(nameToken));
        return;
    }
    if (nameToken.text == "defined") {
        diagnostics.report(DiagCode::InvalidMacroName, nameToken.span(), "'defined' cannot be used as a macro name");
        return;
    }
    pp::Macro macro;
    macro.name = nameToken.text;
    macro.nameLoc = nameToken.loc;
    size_t i = 1;
    auto badParameters = [&](const Token& at, std::string message) {
        diagnostics.report(DiagCode::MalformedMacroParameters, at.span(), std::move(message));
    };
    // A '(' right after the name (no space) starts a parameter list.
    if (i < line.size() && line[i].is(TokenKind::LParen) && !(line[i].flags & kPrecededBySpace)) {
        macro.functionLike = true;
        ++i;
        if (i < line.size() && line[i].is(TokenKind::RParen)) {
            ++i;
        } else {
            for (;;) {
                if (i >= line.size()) {
                    badParameters(line.back(), "missing ')' in the parameter list of macro '" +
                                                   std::string(macro.name) + "'");
                    return;
                }
                const Token& p = line[i++];
                if (p.is(TokenKind::Ellipsis)) {
                    macro.variadic = true;
                    macro.params.push_back("__VA_ARGS__");
                    if (i >= line.size() || !line[i].is(TokenKind::RParen)) {
                        badParameters(i < line.size() ? line[i] : p, "expected ')' after '...' in macro parameters");
                        return;
                    }
                    ++i;
                    break;
                }
                if (!p.is(TokenKind::Identifier)) {
                    badParameters(p, "expected a parameter name, found " + pp::quoted(p));
                    return;
                }
                if (p.text == "__VA_ARGS__") {
                    badParameters(p, "'__VA_ARGS__' cannot be a parameter name; write '...'");
                    return;
                }
                for (std::string_view existing : macro.params)
                    if (existing == p.text) {
                        badParameters(p, "duplicate macro parameter '" + std::string(p.text) + "'");
                        return;
                    }
                macro.params.push_back(p.text);
                if (i < line.size() && line[i].is(TokenKind::Comma)) {
                    ++i;
                    continue;
                }
                if (i < line.size() && line[i].is(TokenKind::RParen)) {
                    ++i;
                    break;
                }
                badParameters(i < line.size() ? line[i] : p,
                              "expected ',' or ')' in macro parameters, found " +
                                  (i < line.size() ? pp::quoted(line[i]) : std::string("end of line")));
                return;
            }
        }
    }

    macro.body.assign(line.begin() + std::ptrdiff_t(i), line.end());
    const size_t n = macro.body.size();
    macro.paramOf.assign(n, -1);
    for (size_t j = 0; j < n; ++j) {
        Token& t = macro.body[j];
        t.flags &= uint8_t(~kAtStartOfLine);
        if (j == 0) t.flags &= uint8_t(~kPrecededBySpace);  // the expansion site decides the first token's space
        if (t.is(TokenKind::Identifier)) {
            for (size_t p = 0; p < macro.params.size(); ++p)
                if (macro.params[p] == t.text) macro.paramOf[j] = int32_t(p);
            if (t.text == "__VA_ARGS__" && !macro.variadic) {
                diagnostics.report(DiagCode::VaArgsOutsideVariadic, t.span(),
                                   "'__VA_ARGS__' can only appear in the body of a variadic macro");
                return;
            }
        } else if (t.is(TokenKind::HashHash)) {
            if (j == 0 || j + 1 == n) {
                diagnostics.report(DiagCode::PasteAtMacroEdge, t.span(),
                                   std::string("'##' cannot appear at the ") + (j == 0 ? "start" : "end") +
                                       " of a macro body");
                return;
            }
            t.flags |= pp::kPasteOperator;
            macro.hasPaste = true;
        }
    }
    if (macro.functionLike) {
        for (size_t j = 0; j < n; ++j) {
            if (!macro.body[j].is(TokenKind::Hash)) continue;
            if (j + 1 >= n || macro.paramOf[j + 1] < 0) {
                diagnostics.report(DiagCode::StringizeNotParameter, macro.body[j].span(),
                                   "'#' is not followed by a parameter of macro '" + std::string(macro.name) + "'");
                return;
            }
        }
    }
    defineMacro(std::move(macro));
}

void Preprocessor::Impl::handleUndef(pp::FileState& file, const Token& directive) {
    readLine(file, line);
    if (line.empty()) {
        diagnostics.report(DiagCode::InvalidMacroName, directive.span(), "macro name missing after #undef");
        return;
    }
    const Token& name = line[0];
    if (name.kind != TokenKind::Identifier) {
        diagnostics.report(DiagCode::InvalidMacroName, name.span(),
                           "macro name must be an identifier, found " + pp::quoted(name));
        return;
    }
    if (name.text == "defined") {
        diagnostics.report(DiagCode::InvalidMacroName, name.span(), "'defined' cannot be used as a macro name");
        return;
    }
    warnExtraTokens(line, 1, "#undef");
    auto found = macros.find(name.text);
    if (found == macros.end()) return;
    if (found->second->builtin != pp::Builtin::None)
        diagnostics.report(DiagCode::BuiltinMacroRedefined, name.span(),
                           "undefining the builtin macro '" + std::string(name.text) + "'");
    macros.erase(found);  // the Macro stays in the arena: an expansion in progress may still use it
}

}  // namespace facet::compiler
