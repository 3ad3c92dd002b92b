// #if, #ifdef, #ifndef, #elif, #else and #endif. A chain of groups lives on `conditionals` from its #if to its
// #endif, and at most one of its groups is taken. A skipped group is read token by token only to find the
// directive that ends it; conditionals nested in it are tracked for their nesting but never evaluated, and
// no other directive in it does anything. Conditionals do not cross files: one left open at the end of a
// file is reported there, at its #if.
#include "PreprocessorImpl.h"

namespace facet::compiler {

bool Preprocessor::Impl::ifdefValue(const Token& name, const std::vector<Token>& tokens, bool wantDefined) {
    std::string directive = "#" + std::string(name.text);
    if (tokens.empty()) {
        diagnostics.report(DiagCode::InvalidMacroName, name.span(), "macro name missing after " + directive);
        return false;
    }
    if (tokens[0].kind != TokenKind::Identifier) {
        diagnostics.report(DiagCode::InvalidMacroName, tokens[0].span(),
                           "macro name must be an identifier, found " + pp::quoted(tokens[0]));
        return false;
    }
    warnExtraTokens(tokens, 1, directive);
    return isDefined(tokens[0].text) == wantDefined;
}

void Preprocessor::Impl::handleIf(pp::FileState& file, const Token& hash, const Token& name, pp::Directive kind) {
    readLine(file, line);
    bool value = kind == pp::Directive::If ? evaluateCondition(name, line)
                                           : ifdefValue(name, line, kind == pp::Directive::Ifdef);
    if (file.guard == pp::GuardState::Start) {
        // The file's first directive is #ifndef: a candidate include guard (handleDirective ruled out others).
        if (line.size() == 1 && line[0].kind == TokenKind::Identifier) {
            file.guard = pp::GuardState::InGuard;
            file.guardName = line[0].text;
        } else {
            file.guard = pp::GuardState::NotGuard;
        }
    }
    conditionals.push_back({directiveSpan(hash, name), name.text, value, false, {}});
    if (!value) skipGroup(file);
}

void Preprocessor::Impl::handleElse(pp::FileState& file, const Token& hash, const Token& name, pp::Directive kind) {
    std::string directive = "#" + std::string(name.text);
    if (conditionals.size() <= file.condBase) {
        diagnostics.report(DiagCode::UnmatchedConditional, directiveSpan(hash, name), directive + " without #if");
        skipLine(file);
        return;
    }
    pp::Conditional& c = conditionals.back();
    if (file.guard == pp::GuardState::InGuard && conditionals.size() - 1 == file.condBase)
        file.guard = pp::GuardState::NotGuard;
    if (c.seenElse) {
        diagnostics.report(DiagCode::ConditionalAfterElse, directiveSpan(hash, name), directive + " after #else")
            .note(c.elseSpan, "the #else is here");
        skipLine(file);
    } else if (kind == pp::Directive::Else) {
        readLine(file, line);
        warnExtraTokens(line, 0, "#else");
        c.seenElse = true;
        c.elseSpan = directiveSpan(hash, name);
    } else {
        skipLine(file);  // not evaluated: the group before it was taken
    }
    // The group that ends here was the one taken, so every later group of the chain is skipped.
    c.taken = true;
    skipGroup(file);
}

void Preprocessor::Impl::handleEndif(pp::FileState& file, const Token& hash, const Token& name) {
    readLine(file, line);
    if (conditionals.size() <= file.condBase) {
        diagnostics.report(DiagCode::UnmatchedConditional, directiveSpan(hash, name), "#endif without #if");
        return;
    }
    warnExtraTokens(line, 0, "#endif");
    conditionalPopped(file);
}

void Preprocessor::Impl::conditionalPopped(pp::FileState& file) {
    if (file.guard == pp::GuardState::InGuard && conditionals.size() - 1 == file.condBase)
        file.guard = pp::GuardState::AfterGuard;
    conditionals.pop_back();
}

void Preprocessor::Impl::skipGroup(pp::FileState& file) {
    pp::QuietLex quiet(quietLex);
    const size_t depth = conditionals.size();  // the chain whose group is skipped is conditionals[depth - 1]
    for (;;) {
        Token hash = lexNext(file);
        if (hash.kind == TokenKind::EndOfFile) {
            // Leave the end for readFileToken, which reports what is still open.
            file.lookahead = hash;
            file.hasLookahead = true;
            return;
        }
        if (hash.kind != TokenKind::Hash || !(hash.flags & kAtStartOfLine)) continue;
        Token name;
        if (!nextOnLine(file, name)) continue;
        pp::Directive kind = name.kind == TokenKind::Identifier ? pp::directiveKind(name.text) : pp::Directive::Unknown;
        switch (kind) {
            case pp::Directive::If:
            case pp::Directive::Ifdef:
            case pp::Directive::Ifndef:
                conditionals.push_back({directiveSpan(hash, name), name.text, true, false, {}});
                skipLine(file);
                break;
            case pp::Directive::Endif:
                if (conditionals.size() > depth) {
                    conditionals.pop_back();
                    skipLine(file);
                    break;
                }
                quiet.set(false);
                readLine(file, line);
                warnExtraTokens(line, 0, "#endif");
                conditionalPopped(file);
                return;
            case pp::Directive::Else:
            case pp::Directive::Elif: {
                pp::Conditional& c = conditionals.back();
                const bool ours = conditionals.size() == depth;
                if (ours && file.guard == pp::GuardState::InGuard && depth - 1 == file.condBase)
                    file.guard = pp::GuardState::NotGuard;
                if (c.seenElse) {
                    diagnostics
                        .report(DiagCode::ConditionalAfterElse, directiveSpan(hash, name),
                                "#" + std::string(name.text) + " after #else")
                        .note(c.elseSpan, "the #else is here");
                    skipLine(file);
                    break;
                }
                if (kind == pp::Directive::Else) {
                    c.seenElse = true;
                    c.elseSpan = directiveSpan(hash, name);
                }
                if (!ours || c.taken) {
                    skipLine(file);
                    break;
                }
                quiet.set(false);
                readLine(file, line);
                if (kind == pp::Directive::Else) {
                    warnExtraTokens(line, 0, "#else");
                    c.taken = true;
                    return;
                }
                if (evaluateCondition(name, line)) {
                    conditionals.back().taken = true;
                    return;
                }
                quiet.set(true);
                break;
            }
            default: skipLine(file); break;
        }
    }
}

}  // namespace facet::compiler
