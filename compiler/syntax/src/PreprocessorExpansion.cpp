// Macro expansion, as C specifies it: a function-like macro's arguments are collected unexpanded, each is
// fully expanded on its own before substitution unless it stands next to # or ##, the substituted body is
// pasted (##) and then rescanned together with what follows it. A macro is disabled while its context (its
// substituted body) is being read; a name of a disabled macro read then is painted and never expanded later,
// even after the context ends (C's "no longer available for further replacement").
//
// Every token an expansion produces is charged twice: to the current top-level expansion (one use of a macro in
// the file, nested expansions included: E0195 past its limit, and the rest of that expansion stays
// unexpanded) and to the translation unit (E0192, after which nothing more is expanded). With nesting limited
// too (E0191), expansion always ends, in time and memory bounded by the input size plus the budgets.
#include "PreprocessorImpl.h"

namespace facet::compiler {

// --- contexts

std::vector<Token> Preprocessor::Impl::takeVector() {
    if (vectorPool.empty()) return {};
    std::vector<Token> tokens = std::move(vectorPool.back());
    vectorPool.pop_back();
    tokens.clear();
    return tokens;
}

void Preprocessor::Impl::recycle(std::vector<Token>&& tokens) {
    if (vectorPool.size() >= 64 || tokens.capacity() > 4096) return;
    tokens.clear();
    vectorPool.push_back(std::move(tokens));
}

void Preprocessor::Impl::pushContext(std::vector<Token> tokens, pp::Macro* macro) {
    if (macro) {
        macro->disabled = true;
        ++macroContexts;
    }
    contexts.push_back(pp::Context{std::move(tokens), 0, macro});
}

void Preprocessor::Impl::pushBack(const Token& token) {
    std::vector<Token> tokens = takeVector();
    tokens.push_back(token);
    pushContext(std::move(tokens), nullptr);
}

void Preprocessor::Impl::popContext() {
    pp::Context& context = contexts.back();
    if (context.macro) {
        context.macro->disabled = false;
        --macroContexts;
    }
    recycle(std::move(context.tokens));
    contexts.pop_back();
}

std::string_view Preprocessor::Impl::intern(std::string_view text) {
    auto found = interned.find(text);
    if (found != interned.end()) return *found;
    std::string_view stored = sources.storeText(std::string(text));
    interned.insert(stored);
    return stored;
}

bool Preprocessor::Impl::chargeTokens(size_t count, const Token& site) {
    if (tokenLimitHit || expansionAborted) return false;
    expandedTokens += count;
    if (expandedTokens - expansionStart > options.maxTokensPerExpansion) {
        expansionAborted = true;
        diagnostics.report(DiagCode::ExpansionTooLarge, expansionSite.span(),
                           "the expansion of macro '" + std::string(expansionSite.text) + "' produced more than " +
                               std::to_string(options.maxTokensPerExpansion) + " tokens; the rest of it is not expanded");
        return false;
    }
    if (expandedTokens <= options.maxExpandedTokens) return true;
    tokenLimitHit = true;
    diagnostics.report(DiagCode::ExpandedTokenLimit, site.span(),
                       "macro expansion produced more than " + std::to_string(options.maxExpandedTokens) +
                           " tokens in this translation unit; nothing more is expanded");
    return false;
}

void Preprocessor::Impl::reportDefinition(Diagnostic& diagnostic, const pp::Macro& macro, bool invocation) {
    if (!macro.nameLoc.valid()) return;
    std::string name(macro.name);
    diagnostic.note(SourceSpan{macro.nameLoc, uint32_t(macro.name.size())},
                    invocation ? "macro '" + name + "' is defined here"
                               : "in the expansion of macro '" + name + "', defined here");
}

// --- reading

bool Preprocessor::Impl::nextUnexpanded(Token& token, size_t floor) {
    for (;;) {
        if (contexts.empty()) {
            token = readFileToken();  // only with floor 0: a floor keeps its context on the stack
            return true;
        }
        pp::Context& context = contexts.back();
        if (context.pos < context.tokens.size()) {
            token = context.tokens[context.pos++];
            if (token.kind == TokenKind::Identifier && macroContexts > 0 && !(token.flags & pp::kPainted)) {
                pp::Macro* macro = findMacro(token.text);
                if (macro && macro->disabled) token.flags |= pp::kPainted;
            }
            return true;
        }
        if (contexts.size() == floor) return false;
        popContext();
    }
}

bool Preprocessor::Impl::nextExpanded(Token& token, size_t floor) {
    for (;;) {
        if (!nextUnexpanded(token, floor)) return false;
        if (token.kind != TokenKind::Identifier || (token.flags & pp::kPainted)) return true;
        pp::Macro* macro = findMacro(token.text);
        if (!macro) return true;
        if (macro->disabled) {
            token.flags |= pp::kPainted;
            return true;
        }
        if (macro->builtin != pp::Builtin::None) {
            token = expandBuiltin(*macro, token);
            return true;
        }
        if (tokenLimitHit || !expandMacro(*macro, token, floor)) return true;
    }
}

// --- one expansion

bool Preprocessor::Impl::expandMacro(pp::Macro& macro, Token& name, size_t floor) {
    if (macroContexts == 0 && argumentDepth == 0) {  // a new top-level expansion
        expansionStart = expandedTokens;
        expansionSite = name;
        expansionAborted = false;
    }
    if (expansionAborted) return false;
    if (macroContexts + argumentDepth >= options.maxExpansionDepth) {
        if (!depthLimitReported) {
            depthLimitReported = true;
            Diagnostic& d = diagnostics.report(DiagCode::MacroExpansionDepthLimit, name.span(),
                                               "macro expansion nested too deeply (limit " +
                                                   std::to_string(options.maxExpansionDepth) + ") at macro '" +
                                                   std::string(name.text) + "'");
            reportDefinition(d, macro);
        }
        name.flags |= pp::kPainted;
        return false;
    }
    std::vector<Token> result = takeVector();
    bool complete = true;
    if (!macro.functionLike) {
        complete = substitute(macro, name, nullptr, result);
    } else {
        // Only a '(' next makes an invocation; anything else is put back and the name stays a name.
        Token next;
        if (!nextUnexpanded(next, floor)) {
            recycle(std::move(result));
            return false;
        }
        if (!next.is(TokenKind::LParen)) {
            pushBack(next);
            recycle(std::move(result));
            return false;
        }
        std::unique_ptr<pp::Arguments> args;
        if (argumentPool.empty()) {
            args = std::make_unique<pp::Arguments>();
        } else {
            args = std::move(argumentPool.back());
            argumentPool.pop_back();
        }
        bool collected = collectArguments(macro, name, floor, *args);
        if (collected) complete = substitute(macro, name, args.get(), result);
        args->tokens.clear();
        args->starts.clear();
        for (std::vector<Token>& expanded : args->expanded) expanded.clear();
        if (argumentPool.size() < 32 && args->tokens.capacity() <= 4096) argumentPool.push_back(std::move(args));
        if (!collected) {
            recycle(std::move(result));
            return true;  // diagnosed; the invocation is dropped
        }
    }
    if (!complete) {  // a budget ran out (diagnosed): half a substitution means nothing, so it is dropped
        recycle(std::move(result));
        return true;
    }
    pushContext(std::move(result), &macro);
    return true;
}

bool Preprocessor::Impl::collectArguments(const pp::Macro& macro, const Token& name, size_t floor,
                                          pp::Arguments& args) {
    const size_t params = macro.params.size();
    args.starts.push_back(0);
    int depth = 0;
    for (;;) {
        Token t;
        bool got = nextUnexpanded(t, floor);
        if (!got || t.is(TokenKind::EndOfFile)) {
            Diagnostic& d = diagnostics.report(DiagCode::UnterminatedMacroCall, name.span(),
                                               "unterminated argument list invoking macro '" +
                                                   std::string(macro.name) + "'");
            reportDefinition(d, macro, true);
            if (got) pushBack(t);  // the end of a file still ends it
            return false;
        }
        if (t.is(TokenKind::LParen)) {
            ++depth;
        } else if (t.is(TokenKind::RParen)) {
            if (depth == 0) break;
            --depth;
        } else if (t.is(TokenKind::Comma) && depth == 0 && !(macro.variadic && args.starts.size() == params)) {
            args.starts.push_back(uint32_t(args.tokens.size()));
            continue;
        }
        args.tokens.push_back(t);
    }
    args.starts.push_back(uint32_t(args.tokens.size()));
    size_t given = args.count();
    if (params == 0 && given == 1 && args.tokens.empty()) {  // F(): no arguments, not one empty one
        args.starts.pop_back();
        given = 0;
    }
    if (macro.variadic && given + 1 == params) {  // the variadic part left out: empty
        args.starts.push_back(uint32_t(args.tokens.size()));
        ++given;
    }
    if (given != params) {
        const size_t needed = macro.variadic ? params - 1 : params;
        std::string message = "macro '" + std::string(macro.name) + "' takes " + (macro.variadic ? "at least " : "") +
                              std::to_string(needed) + (needed == 1 ? " argument" : " arguments") + ", but " +
                              std::to_string(given) + (given == 1 ? " was" : " were") + " given";
        reportDefinition(diagnostics.report(DiagCode::MacroArgumentCount, name.span(), std::move(message)), macro, true);
        return false;
    }
    if (args.expanded.size() < params) args.expanded.resize(params);
    args.isExpanded.assign(params, false);
    return true;
}

const std::vector<Token>& Preprocessor::Impl::expandedArgument(pp::Arguments& args, size_t index) {
    std::vector<Token>& out = args.expanded[index];
    if (args.isExpanded[index]) return out;
    args.isExpanded[index] = true;
    if (args.empty(index)) return out;
    // Expanded on its own, as if it were the rest of the file: the floor stops it at the argument's end.
    std::vector<Token> tokens = takeVector();
    tokens.assign(args.begin(index), args.end(index));
    pushContext(std::move(tokens), nullptr);
    const size_t floor = contexts.size();
    ++argumentDepth;
    Token t;
    while (nextExpanded(t, floor)) out.push_back(t);
    --argumentDepth;
    popContext();
    return out;
}

bool Preprocessor::Impl::substitute(const pp::Macro& macro, const Token& name, pp::Arguments* args,
                                    std::vector<Token>& out) {
    const std::vector<Token>& body = macro.body;
    const size_t n = body.size();
    if (!chargeTokens(n + 1, name)) return false;
    const int32_t vaIndex = macro.variadic ? int32_t(macro.params.size() - 1) : -1;
    auto fromBody = [&](const Token& b) {
        Token t = b;
        t.loc = name.loc;
        t.flags = uint8_t((b.flags & (kPrecededBySpace | pp::kPasteOperator)) | kFromMacroExpansion);
        return t;
    };
    // An argument's tokens keep their own locations; the first takes the spacing of the parameter's place.
    auto appendArgument = [&](const Token* begin, const Token* end, uint8_t space) {
        if (!chargeTokens(size_t(end - begin), name)) return false;
        for (const Token* a = begin; a != end; ++a) {
            Token t = *a;
            t.flags |= kFromMacroExpansion;
            if (a == begin) t.flags = uint8_t((t.flags & ~pp::kSpaceFlags) | space);
            out.push_back(t);
        }
        return true;
    };
    for (size_t i = 0; i < n; ++i) {
        const Token& b = body[i];
        const int32_t p = macro.paramOf[i];
        if (args && b.is(TokenKind::Hash) && i + 1 < n && macro.paramOf[i + 1] >= 0) {
            const size_t q = size_t(macro.paramOf[i + 1]);
            out.push_back(stringize(args->begin(q), args->end(q), name, b.flags & kPrecededBySpace));
            ++i;
            continue;
        }
        if (args && vaIndex >= 0 && b.is(TokenKind::Comma) && i + 2 < n && (body[i + 1].flags & pp::kPasteOperator) &&
            macro.paramOf[i + 2] == vaIndex) {
            // GNU `, ## __VA_ARGS__`: the comma goes when there are no variadic arguments.
            const size_t va = size_t(vaIndex);
            if (!args->empty(va)) {
                out.push_back(fromBody(b));
                if (!appendArgument(args->begin(va), args->end(va), body[i + 2].flags & kPrecededBySpace)) return false;
            }
            i += 2;
            continue;
        }
        if (args && p >= 0) {
            const size_t q = size_t(p);
            const uint8_t space = b.flags & kPrecededBySpace;
            const bool nextToPaste = (i > 0 && (body[i - 1].flags & pp::kPasteOperator)) ||
                                     (i + 1 < n && (body[i + 1].flags & pp::kPasteOperator));
            if (nextToPaste) {
                if (args->empty(q)) {
                    Token marker = fromBody(b);  // a placemarker: pasting with it gives the other operand
                    marker.kind = TokenKind::Invalid;
                    marker.text = {};
                    out.push_back(marker);
                } else if (!appendArgument(args->begin(q), args->end(q), space)) {
                    return false;
                }
            } else {
                const std::vector<Token>& expanded = expandedArgument(*args, q);
                if (!appendArgument(expanded.data(), expanded.data() + expanded.size(), space)) return false;
            }
            continue;
        }
        out.push_back(fromBody(b));
    }
    if (macro.hasPaste) pasteTokens(macro, name, out);
    if (!out.empty()) out[0].flags = uint8_t((out[0].flags & ~pp::kSpaceFlags) | (name.flags & pp::kSpaceFlags));
    return true;
}

void Preprocessor::Impl::expandLine(const std::vector<Token>& tokens, std::vector<Token>& out, bool keepDefined) {
    if (tokens.empty()) return;
    std::vector<Token> copy = takeVector();
    copy.assign(tokens.begin(), tokens.end());
    pushContext(std::move(copy), nullptr);
    const size_t floor = contexts.size();
    Token t;
    while (nextExpanded(t, floor)) {
        out.push_back(t);
        if (keepDefined && t.isIdentifier("defined")) {
            if (!nextUnexpanded(t, floor)) break;
            out.push_back(t);
            if (t.is(TokenKind::LParen)) {
                if (!nextUnexpanded(t, floor)) break;
                out.push_back(t);
            }
        }
    }
    popContext();
}

}  // namespace facet::compiler
