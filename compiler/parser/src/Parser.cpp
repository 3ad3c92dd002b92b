// The parser's core: the token cursor (with `>>` splitting for nested generics), diagnostics and recovery,
// speculation, and the module loop.
#include <algorithm>
#include <array>

#include "ParserImpl.h"

namespace facet::compiler {

Parser::Parser(const std::vector<Token>& tokens, const SourceManager& sources, DiagnosticSink& diagnostics,
               ast::AstContext& context)
    : m_impl(std::make_unique<detail::ParserImpl>(tokens, sources, diagnostics, context)) {}
Parser::~Parser() = default;
void Parser::setMaxNestingDepth(uint32_t depth) { m_impl->maxDepth = std::max<uint32_t>(depth, 1); }
ast::ModuleDecl* Parser::parseModule() { return m_impl->parseModule(); }
ast::Expr* Parser::parseExpression() { return m_impl->parseStandaloneExpression(); }

namespace detail {

bool startsDeclarationKeyword(Keyword keyword) {
    switch (keyword) {
        case Keyword::Struct:
        case Keyword::Class:
        case Keyword::Interface:
        case Keyword::Extension:
        case Keyword::Enum:
        case Keyword::Typedef:
        case Keyword::Typealias:
        case Keyword::AssociatedType:
        case Keyword::Namespace:
        case Keyword::CBuffer:
        case Keyword::TBuffer:
        case Keyword::Import:
        case Keyword::LegacyImport:
        case Keyword::Generic:
        case Keyword::Init:
        case Keyword::Let:
        case Keyword::Var:
            return true;
        default:
            return false;
    }
}


namespace {

bool isOpener(TokenKind k) { return k == TokenKind::LParen || k == TokenKind::LBracket || k == TokenKind::LBrace; }
bool isCloser(TokenKind k) { return k == TokenKind::RParen || k == TokenKind::RBracket || k == TokenKind::RBrace; }

std::string quoted(TokenKind kind) { return "'" + std::string(punctuatorSpelling(kind)) + "'"; }

}  // namespace

ParserImpl::ParserImpl(const std::vector<Token>& tokens, const SourceManager& sources, DiagnosticSink& diagnostics,
                       AstContext& context)
    : m_sources(sources), m_diagnostics(diagnostics), m_context(context), m_locator(sources) {
    // Invalid tokens were diagnosed by the lexer; the parser does not see them. The vector must end with
    // EndOfFile; one is added when it does not.
    bool clean = !tokens.empty() && tokens.back().is(TokenKind::EndOfFile) &&
                 std::none_of(tokens.begin(), tokens.end(), [](const Token& t) { return t.is(TokenKind::Invalid); });
    if (clean) {
        m_tokens = tokens.data();
        m_count = uint32_t(tokens.size());
    } else {
        for (const Token& t : tokens)
            if (!t.is(TokenKind::Invalid) && !t.is(TokenKind::EndOfFile)) m_ownTokens.push_back(t);
        Token eof;
        eof.kind = TokenKind::EndOfFile;
        if (!tokens.empty()) {
            const Token& last = tokens.back();
            eof.loc = last.is(TokenKind::EndOfFile) ? last.loc : last.loc.advanced(uint32_t(last.text.size()));
        }
        m_ownTokens.push_back(eof);
        m_tokens = m_ownTokens.data();
        m_count = uint32_t(m_ownTokens.size());
    }
    m_scratch.reserve(256);
}

Token ParserImpl::advance() {
    Token token = peek();
    if (m_split) {
        m_split = false;
        if (m_pos + 1 < m_count) ++m_pos;
    } else if (m_pos + 1 < m_count) {
        ++m_pos;
    }
    m_prevEnd = token.loc.raw + uint32_t(token.text.size());
    return token;
}

void ParserImpl::restore(const State& state) {
    m_pos = state.pos;
    m_split = state.split;
    m_splitToken = state.splitToken;
    m_prevEnd = state.prevEnd;
    m_scratch.resize(state.scratch);
    m_recovering = state.recovering;
    m_deferred.resize(state.deferred);
}

void ParserImpl::commitSpeculation() {
    if (m_speculating) return;
    for (Diagnostic& deferred : m_deferred) {
        Diagnostic& d = m_diagnostics.report(deferred.code, deferred.span, std::move(deferred.message));
        for (DiagnosticNote& note : deferred.notes) d.note(note.span, std::move(note.message));
    }
    m_deferred.clear();
}

bool ParserImpl::expect(TokenKind kind) {
    if (at(kind)) {
        advance();
        m_recovering = false;
        return true;
    }
    errorExpected(DiagCode::ExpectedToken, quoted(kind));
    return false;
}

bool ParserImpl::expectClosing(TokenKind closer, const Token& opener) {
    if (at(closer)) {
        advance();
        m_recovering = false;
        return true;
    }
    Diagnostic* d = atEnd() ? error(DiagCode::UnclosedDelimiter, peek().span(),
                                    "expected " + quoted(closer) + " before the end of the file")
                            : errorExpected(DiagCode::ExpectedToken, quoted(closer));
    if (d) d->note(opener.span(), "to match this " + quoted(opener.kind));
    return false;
}

bool ParserImpl::expectGenericClose() {
    const Token& t = peek();
    TokenKind rest;
    switch (t.kind) {
        case TokenKind::Greater:
            advance();
            m_recovering = false;
            return true;
        case TokenKind::GreaterGreater:
            rest = TokenKind::Greater;
            break;
        case TokenKind::GreaterGreaterEqual:
            rest = TokenKind::GreaterEqual;
            break;
        case TokenKind::GreaterEqual:
            rest = TokenKind::Equal;
            break;
        default:
            errorExpected(DiagCode::ExpectedToken, "'>'");
            return false;
    }
    // Take the first '>' of the token; what remains becomes the current token.
    Token remainder = t;
    remainder.kind = rest;
    remainder.loc = t.loc.advanced(1);
    remainder.text = t.text.substr(1);
    remainder.flags = 0;
    m_prevEnd = t.loc.raw + 1;
    m_split = true;
    m_splitToken = remainder;
    m_recovering = false;
    return true;
}

Identifier ParserImpl::expectName(std::string_view what) {
    if (atName()) return takeName();
    errorExpected(DiagCode::ExpectedName, what);
    return {};
}

std::string ParserImpl::describe(const Token& token) const {
    switch (token.kind) {
        case TokenKind::EndOfFile:
            return "end of file";
        case TokenKind::Identifier:
            return (isReservedWord(token.text) ? "keyword '" : "identifier '") + std::string(token.text) + "'";
        case TokenKind::IntegerLiteral:
        case TokenKind::FloatLiteral:
        case TokenKind::StringLiteral:
        case TokenKind::CharLiteral:
            return std::string(tokenKindName(token.kind)) + " " + std::string(token.text);
        default:
            return std::string(tokenKindName(token.kind));
    }
}

Diagnostic* ParserImpl::error(DiagCode code, SourceSpan span, std::string message) {
    ++m_failures;
    if (m_speculating || m_recovering || (span.begin.valid() && span.begin == m_lastErrorLoc)) return nullptr;
    m_recovering = true;
    m_lastErrorLoc = span.begin;
    return &m_diagnostics.report(code, span, std::move(message));
}

Diagnostic* ParserImpl::errorExpected(DiagCode code, std::string_view what) {
    return error(code, peek().span(), "expected " + std::string(what) + ", found " + describe(peek()));
}

Diagnostic* ParserImpl::reportMisuse(DiagCode code, SourceSpan span, std::string message) {
    // Misplaced but well-formed constructs: the parse goes on normally, so no recovery state is entered, and
    // a speculation that meets one still succeeds; its diagnostic waits for the speculation to be kept.
    if (m_speculating) {
        m_deferred.push_back(Diagnostic{code, defaultSeverity(code), span, std::move(message), {}});
        return &m_deferred.back();
    }
    return &m_diagnostics.report(code, span, std::move(message));
}

namespace {

bool startsStatementLine(const ParserImpl& p) {
    const Token& t = p.peek();
    if (t.is(TokenKind::LBracket)) return true;
    if (!t.is(TokenKind::Identifier)) return false;
    switch (keywordOf(t.text)) {
        case Keyword::If:
        case Keyword::For:
        case Keyword::While:
        case Keyword::Do:
        case Keyword::Switch:
        case Keyword::Return:
        case Keyword::Break:
        case Keyword::Continue:
        case Keyword::Discard:
        case Keyword::Case:
        case Keyword::Default:
            return true;
        default:
            return !isReservedWord(t.text) && p.peekAt(1).is(TokenKind::Identifier);  // `Type name`
    }
}

bool startsDeclarationLine(const ParserImpl& p) {
    const Token& t = p.peek();
    if (t.is(TokenKind::LBracket)) return true;
    if (!t.is(TokenKind::Identifier)) return false;
    ModifierKind modifier;
    if (modifierFromSpelling(t.text, modifier)) return true;
    if (startsDeclarationKeyword(keywordOf(t.text))) return true;
    return !isReservedWord(t.text) && p.peekAt(1).is(TokenKind::Identifier);  // `Type name`
}

}  // namespace

void ParserImpl::syncStatement() { syncTo(false); }
void ParserImpl::syncDeclaration() { syncTo(true); }

void ParserImpl::syncTo(bool declarations) {
    // The openers skipped so far: a '}' closes up to its '{' (so a stray '(' cannot swallow the enclosing
    // body's '}'), and a '}' with no '{' skipped belongs to the enclosing construct.
    std::vector<TokenKind> open;
    auto braceOpen = [&] { return std::find(open.begin(), open.end(), TokenKind::LBrace) != open.end(); };
    for (;;) {
        const Token& t = peek();
        TokenKind k = t.kind;
        if (k == TokenKind::EndOfFile) break;
        if (!braceOpen()) {
            if (k == TokenKind::Semicolon) {
                advance();
                break;
            }
            if (k == TokenKind::RBrace) break;
            // The callers' loops make sure that every round consumes a token, so stopping at once is safe.
            if (open.empty() && t.atStartOfLine() &&
                (declarations ? startsDeclarationLine(*this) : startsStatementLine(*this)))
                break;
        }
        if (isOpener(k)) {
            open.push_back(k);
        } else if (k == TokenKind::RBrace) {
            while (!open.empty() && open.back() != TokenKind::LBrace) open.pop_back();
            open.pop_back();
            if (!braceOpen()) {
                advance();  // a braced body ended: the construct is over
                break;
            }
        } else if (isCloser(k)) {
            TokenKind opener = k == TokenKind::RParen ? TokenKind::LParen : TokenKind::LBracket;
            if (!open.empty() && open.back() == opener) open.pop_back();  // else a stray one, skipped
        }
        advance();
    }
    m_recovering = false;
}

void ParserImpl::skipNestedRemainder() {
    uint32_t depth = 0;
    for (;;) {
        TokenKind k = peekKind();
        if (k == TokenKind::EndOfFile) return;
        if (depth == 0 && (isCloser(k) || k == TokenKind::Semicolon)) return;
        if (isOpener(k))
            ++depth;
        else if (isCloser(k))
            --depth;
        advance();
    }
}

void ParserImpl::nestingTooDeep() {
    if (speculating()) {
        // Every enclosing speculation fails at once: the cursor jumps to the end, so none of them parses on
        // (restore() brings it back). The flag tells them why, and they then parse for real, which reports it.
        ++m_failures;
        m_depthAborted = true;
        m_split = false;
        m_pos = m_count - 1;
        return;
    }
    // One report per top-level declaration: what is left of a deep construct may hit the limit again.
    if (!m_depthReported)
        error(DiagCode::NestingTooDeep, peek().span(),
              "nesting is deeper than the limit of " + std::to_string(maxDepth) + " levels");
    m_depthReported = true;
    m_recovering = true;
    skipNestedRemainder();
}

void ParserImpl::setParents(ArenaSpan<Decl*> decls, Decl* parent) {
    for (Decl* d : decls) d->parent = parent;
}

ModuleDecl* ParserImpl::parseModule() {
    ModuleDecl* module = make<ModuleDecl>(peek());
    Container container{DeclContext::Module, module, {}};
    size_t members = mark();
    while (!atEnd()) {
        uint32_t before = m_pos;
        bool splitBefore = m_split;
        TokenKind k = peekKind();
        if (isCloser(k)) {
            Token stray = advance();
            std::string opener = k == TokenKind::RBrace ? "'{'" : k == TokenKind::RParen ? "'('" : "'['";
            error(DiagCode::UnmatchedClosingDelimiter, stray.span(), quoted(k) + " has no matching " + opener);
            m_recovering = false;
            continue;
        }
        size_t first = mark();
        m_depthReported = false;
        parseDeclaration(container);
        for (size_t i = first; i < mark() && !m_firstDeclaration.begin.valid(); ++i)
            if (!m_scratch[i]->is<ModuleNameDecl>()) m_firstDeclaration = m_scratch[i]->span;
        if (m_recovering) syncDeclaration();
        if (m_pos == before && m_split == splitBefore) advance();  // every round consumes a token
    }
    module->members = popList<Decl>(members);
    setParents(module->members, module);
    return finish(module);
}

Expr* ParserImpl::parseStandaloneExpression() {
    Expr* expr = parseExpression();
    if (!atEnd()) errorExpected(DiagCode::ExpectedToken, "the end of the expression");
    return expr;
}

GenericParamList* ParserImpl::takePendingGenerics() {
    GenericParamList* generics = m_pendingGenerics;
    m_pendingGenerics = nullptr;
    return generics;
}

}  // namespace detail
}  // namespace facet::compiler
