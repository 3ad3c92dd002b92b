// The preprocessor's run: predefined macros, the stack of files, directive lines, the dispatch of directives,
// and the directives that need no other part (#error, #warning, #line, #pragma). See PreprocessorImpl.h for
// how the parts fit together.
#include "facet/compiler/Preprocessor.h"

#include <algorithm>

#include "PreprocessorImpl.h"

namespace facet::compiler {

namespace pp {

Directive directiveKind(std::string_view name) {
    static const std::pair<std::string_view, Directive> kNames[] = {
        {"define", Directive::Define}, {"undef", Directive::Undef},     {"include", Directive::Include},
        {"if", Directive::If},         {"ifdef", Directive::Ifdef},     {"ifndef", Directive::Ifndef},
        {"elif", Directive::Elif},     {"else", Directive::Else},       {"endif", Directive::Endif},
        {"error", Directive::Error},   {"warning", Directive::Warning}, {"line", Directive::Line},
        {"pragma", Directive::Pragma},
    };
    for (const auto& [spelling, kind] : kNames)
        if (spelling == name) return kind;
    return Directive::Unknown;
}

std::string spell(const Token* begin, const Token* end) {
    std::string text;
    for (const Token* t = begin; t != end; ++t) {
        if (t != begin && (t->flags & kSpaceFlags)) text += ' ';
        text += t->text;
    }
    return text;
}

std::string quoted(const Token& token) {
    if (token.kind == TokenKind::EndOfFile) return "end of line";
    return "'" + std::string(token.text) + "'";
}

}  // namespace pp

Preprocessor::Preprocessor(SourceManager& sources, DiagnosticSink& diagnostics, PreprocessorOptions options)
    : m_sources(sources), m_diagnostics(diagnostics), m_options(std::move(options)) {}

Preprocessor::~Preprocessor() = default;

std::vector<Token> Preprocessor::preprocess(FileId mainFile) {
    Impl impl(m_sources, m_diagnostics, m_options);
    std::vector<Token> tokens = impl.run(mainFile);
    m_filesRead = std::move(impl.filesRead);
    return tokens;
}

Preprocessor::Impl::Impl(SourceManager& sourceManager, DiagnosticSink& sink, const PreprocessorOptions& opts)
    : sources(sourceManager), diagnostics(sink), options(opts) {}

std::vector<Token> Preprocessor::Impl::run(FileId mainFile) {
    defineBuiltin("__LINE__", pp::Builtin::Line);
    defineBuiltin("__FILE__", pp::Builtin::File);
    defineBuiltin("__COUNTER__", pp::Builtin::Counter);
    if (!options.defines.empty()) {
        std::string text;
        for (const auto& [name, value] : options.defines) {
            // One line each: no line breaks inside, and no final backslash that would continue into the next.
            std::string line = "#define " + name + " " + value;
            std::replace(line.begin(), line.end(), '\n', ' ');
            std::replace(line.begin(), line.end(), '\r', ' ');
            text += line + (line.back() == '\\' ? " \n" : "\n");
        }
        runDirectivesOnly("<command line>", std::move(text));
    }
    // What Slang predefines for .slang sources (slang-compiler.cpp), unless -D gave the name already.
    static const std::pair<std::string_view, std::string_view> kPredefined[] = {
        {"__SLANG__", "1"}, {"__SLANG_COMPILER__", "1"}, {"__HLSL_VERSION", "2018"}, {"__HLSL__", "0"}};
    std::string predefined;
    for (const auto& [name, value] : kPredefined)
        if (!isDefined(name)) predefined += "#define " + std::string(name) + " " + std::string(value) + "\n";
    runDirectivesOnly("<built-in>", std::move(predefined));

    pushFile(mainFile, true);
    std::vector<Token> out;
    // Dense code has about one token per two to three characters: reserve once (untouched pages cost nothing).
    out.reserve(sources.file(mainFile).contents.size() / 2 + 16);
    Token token;
    for (;;) {
        nextExpanded(token, 0);
        if (token.kind == TokenKind::EndOfFile) {
            if (token.flags & pp::kIncludeEnd) continue;
            break;
        }
        token.flags &= uint8_t(~pp::kPrivateFlags);
        out.push_back(token);
    }
    token.flags &= uint8_t(~pp::kPrivateFlags);
    out.push_back(token);
    while (!contexts.empty()) popContext();
    files.clear();
    return out;
}

void Preprocessor::Impl::pushFile(FileId id, bool record) {
    auto state = std::make_unique<pp::FileState>(sources, id);
    state->condBase = conditionals.size();
    files.push_back(std::move(state));
    if (record && filesReadSet.insert(id).second) filesRead.push_back(id);
}

void Preprocessor::Impl::runDirectivesOnly(std::string path, std::string text) {
    FileId id = sources.addFile(std::move(path), std::move(text));
    pushFile(id, false);
    // Only directives are expected; anything else (a -D value cannot start a line) is dropped.
    while (readFileToken().kind != TokenKind::EndOfFile) {
    }
    files.pop_back();
}

Token Preprocessor::Impl::readFileToken() {
    for (;;) {
        pp::FileState& file = *files.back();
        if (file.pendingPop) {
            files.pop_back();
            continue;
        }
        Token token = lexNext(file);
        if (token.kind == TokenKind::Hash && (token.flags & kAtStartOfLine)) {
            handleDirective(file, token);
            continue;
        }
        if (token.kind == TokenKind::EndOfFile) {
            if (!file.ended) endOfFile(file);
            if (files.size() > 1) {
                file.pendingPop = true;
                token.flags |= pp::kIncludeEnd;
            }
            return token;
        }
        if (file.guard != pp::GuardState::InGuard) file.guard = pp::GuardState::NotGuard;
        return token;
    }
}

void Preprocessor::Impl::endOfFile(pp::FileState& file) {
    file.ended = true;
    for (size_t i = file.condBase; i < conditionals.size(); ++i) {
        const pp::Conditional& c = conditionals[i];
        diagnostics.report(DiagCode::UnterminatedConditional, c.span,
                           "#" + std::string(c.directive) + " without #endif");
    }
    conditionals.resize(file.condBase);
    if (file.guard == pp::GuardState::AfterGuard) includeGuards[file.id] = file.guardName;
}

Token Preprocessor::Impl::lexNext(pp::FileState& file) {
    Token token;
    if (file.hasLookahead) {
        token = file.lookahead;
        file.hasLookahead = false;
    } else {
        token = file.lexer.next();
    }
    if (!file.lexSink.diagnostics().empty()) flushLexDiagnostics(file);
    return token;
}

bool Preprocessor::Impl::nextOnLine(pp::FileState& file, Token& token) {
    if (file.hasLookahead) return false;  // the line has ended already
    token = file.lexer.next();
    if (token.kind == TokenKind::EndOfFile || (token.flags & kAtStartOfLine)) {
        // The next line's first token: its lexer diagnostics wait until it is read, in the mode of then.
        file.lookahead = token;
        file.hasLookahead = true;
        return false;
    }
    if (!file.lexSink.diagnostics().empty()) flushLexDiagnostics(file);
    return true;
}

void Preprocessor::Impl::readLine(pp::FileState& file, std::vector<Token>& out) {
    out.clear();
    Token token;
    while (nextOnLine(file, token)) out.push_back(token);
}

void Preprocessor::Impl::skipLine(pp::FileState& file) {
    pp::QuietLex quiet(quietLex);
    Token token;
    while (nextOnLine(file, token)) {
    }
}

void Preprocessor::Impl::flushLexDiagnostics(pp::FileState& file) {
    for (const Diagnostic& d : file.lexSink.diagnostics()) {
        // An unterminated comment swallows the rest of the file, so it matters even in a skipped group.
        if (quietLex && d.code != DiagCode::UnterminatedComment) continue;
        Diagnostic& forwarded = diagnostics.report(d.code, d.span, d.message);
        for (const DiagnosticNote& note : d.notes) forwarded.note(note.span, note.message);
    }
    file.lexSink.clear();
}

SourceSpan Preprocessor::Impl::directiveSpan(const Token& hash, const Token& name) const {
    return SourceSpan{hash.loc, uint32_t(name.loc.raw + name.text.size() - hash.loc.raw)};
}

void Preprocessor::Impl::warnExtraTokens(const std::vector<Token>& tokens, size_t from, std::string_view directive) {
    if (tokens.size() <= from) return;
    diagnostics.report(DiagCode::ExtraDirectiveTokens, tokens[from].span(),
                       "extra tokens at the end of " + std::string(directive) + " are ignored");
}

void Preprocessor::Impl::handleDirective(pp::FileState& file, const Token& hash) {
    Token name;
    if (!nextOnLine(file, name)) return;  // the null directive: '#' alone on its line
    pp::Directive kind = name.kind == TokenKind::Identifier ? pp::directiveKind(name.text) : pp::Directive::Unknown;
    // Include-guard detection: only `#ifndef G` may come first, and nothing after the guard's #endif.
    if ((file.guard == pp::GuardState::Start && kind != pp::Directive::Ifndef) ||
        file.guard == pp::GuardState::AfterGuard)
        file.guard = pp::GuardState::NotGuard;
    switch (kind) {
        case pp::Directive::Define: handleDefine(file, name); break;
        case pp::Directive::Undef: handleUndef(file, name); break;
        case pp::Directive::Include: handleInclude(file, hash, name); break;
        case pp::Directive::If:
        case pp::Directive::Ifdef:
        case pp::Directive::Ifndef: handleIf(file, hash, name, kind); break;
        case pp::Directive::Elif:
        case pp::Directive::Else: handleElse(file, hash, name, kind); break;
        case pp::Directive::Endif: handleEndif(file, hash, name); break;
        case pp::Directive::Error:
        case pp::Directive::Warning: handleMessage(file, hash, name, kind == pp::Directive::Error); break;
        case pp::Directive::Line: handleLine(file, name); break;
        case pp::Directive::Pragma: handlePragma(file, name); break;
        case pp::Directive::Unknown:
            if (name.kind == TokenKind::Identifier)
                diagnostics.report(DiagCode::UnknownDirective, directiveSpan(hash, name),
                                   "unknown preprocessor directive '#" + std::string(name.text) + "'");
            else
                diagnostics.report(DiagCode::UnknownDirective, name.span(),
                                   "expected a directive name after '#', found " + pp::quoted(name));
            skipLine(file);
            break;
    }
}

void Preprocessor::Impl::handleMessage(pp::FileState& file, const Token& hash, const Token& name, bool isError) {
    {
        // The message is free text: an apostrophe in it is no unterminated character literal.
        pp::QuietLex quiet(quietLex);
        readLine(file, line);
    }
    std::string text = pp::spell(line.data(), line.data() + line.size());
    std::string message = "#" + std::string(name.text) + (text.empty() ? "" : " " + text);
    diagnostics.report(isError ? DiagCode::ErrorDirective : DiagCode::WarningDirective, directiveSpan(hash, name),
                       std::move(message));
}

void Preprocessor::Impl::handleLine(pp::FileState& file, const Token& name) {
    // #line is checked for its form, then ignored: locations stay those of the real files.
    readLine(file, line);
    std::vector<Token> tokens = takeVector();
    expandLine(line, tokens, false);
    auto bad = [&](SourceSpan at, std::string message) {
        diagnostics.report(DiagCode::MalformedLineDirective, at, std::move(message));
    };
    const Token* number = tokens.empty() ? nullptr : &tokens[0];
    bool digits = number && number->kind == TokenKind::IntegerLiteral &&
                  std::all_of(number->text.begin(), number->text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!number) {
        bad(name.span(), "#line expects a line number");
    } else if (!digits) {
        bad(number->span(), "#line expects a decimal line number, found " + pp::quoted(*number));
    } else {
        uint64_t value = 0;
        for (char c : number->text) value = std::min<uint64_t>(value * 10 + uint64_t(c - '0'), uint64_t(1) << 40);
        if (value == 0 || value > 2147483647u)
            bad(number->span(), "line number " + std::string(number->text) + " is out of range (1 to 2147483647)");
        else if (tokens.size() > 1 && tokens[1].kind != TokenKind::StringLiteral)
            bad(tokens[1].span(), "#line expects a file name string after the line number, found " +
                                      pp::quoted(tokens[1]));
        else if (tokens.size() > 2)
            bad(tokens[2].span(), "unexpected " + pp::quoted(tokens[2]) + " at the end of #line");
    }
    recycle(std::move(tokens));
}

void Preprocessor::Impl::handlePragma(pp::FileState& file, const Token& name) {
    {
        pp::QuietLex quiet(quietLex);
        readLine(file, line);
    }
    if (line.empty()) return;  // an empty pragma does nothing
    if (line[0].kind != TokenKind::Identifier) {
        diagnostics.report(DiagCode::MalformedPragma, line[0].span(),
                           "expected a pragma name after #pragma, found " + pp::quoted(line[0]));
        return;
    }
    if (line[0].text == "once") {
        warnExtraTokens(line, 1, "#pragma once");
        onceFiles.insert(file.id);
    }
    // Every other pragma (warning, pack_matrix, message, ...) is ignored.
}

}  // namespace facet::compiler
