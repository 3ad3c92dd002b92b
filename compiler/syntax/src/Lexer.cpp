#include "facet/compiler/Lexer.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cctype>

namespace facet::compiler {

namespace {

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isHexDigit(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

struct Punctuator {
    std::string_view spelling;
    TokenKind kind;
};

/// Punctuators grouped by first character, longest first within a group, so the lexer takes ">>=" before
/// ">>" before ">" after looking at one short list instead of the whole table.
struct PunctuatorTable {
    std::array<std::vector<Punctuator>, 128> byFirstChar;
    PunctuatorTable() {
        const Punctuator all[] = {
#define FACET_TOKEN_ROW(name, spelling) {spelling, TokenKind::name},
            FACET_PUNCTUATORS(FACET_TOKEN_ROW)
#undef FACET_TOKEN_ROW
        };
        for (const Punctuator& p : all) byFirstChar[static_cast<unsigned char>(p.spelling[0])].push_back(p);
        for (auto& group : byFirstChar)
            std::stable_sort(group.begin(), group.end(), [](const Punctuator& a, const Punctuator& b) {
                return a.spelling.size() > b.spelling.size();
            });
    }
};

const PunctuatorTable& punctuators() {
    static const PunctuatorTable table;
    return table;
}

}  // namespace

Lexer::Lexer(const SourceManager& sources, FileId file, DiagnosticSink& diagnostics)
    : m_sources(sources), m_file(sources.file(file)), m_diagnostics(diagnostics), m_text(m_file.contents) {}

char Lexer::peek(uint32_t ahead) const { return m_pos + ahead < m_text.size() ? m_text[m_pos + ahead] : '\0'; }

Token Lexer::make(TokenKind kind, uint32_t start, uint32_t end) {
    Token token;
    token.kind = kind;
    token.loc = m_sources.locationOf(m_file.id, start);
    token.text = m_text.substr(start, end - start);
    return token;
}

uint8_t Lexer::skipTrivia() {
    uint8_t flags = 0;
    while (m_pos < m_text.size()) {
        char c = m_text[m_pos];
        if (c == '\n') {
            m_atLineStart = true;
            flags = 0;
            ++m_pos;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            flags |= kPrecededBySpace;
            ++m_pos;
        } else if (c == '\\' && (peek(1) == '\n' || (peek(1) == '\r' && peek(2) == '\n'))) {
            // A continued line: the next line is part of this one (multi-line macros).
            m_pos += peek(1) == '\n' ? 2 : 3;
            flags |= kPrecededBySpace;
        } else if (c == '/' && peek(1) == '/') {
            while (m_pos < m_text.size() && m_text[m_pos] != '\n') {
                // A line comment ending in a backslash continues too, as in C.
                if (m_text[m_pos] == '\\' && peek(1) == '\n') ++m_pos;
                ++m_pos;
            }
            flags |= kPrecededBySpace;
        } else if (c == '/' && peek(1) == '*') {
            uint32_t start = m_pos;
            m_pos += 2;
            bool closed = false;
            while (m_pos < m_text.size()) {
                if (m_text[m_pos] == '*' && peek(1) == '/') {
                    m_pos += 2;
                    closed = true;
                    break;
                }
                if (m_text[m_pos] == '\n') m_atLineStart = true;
                ++m_pos;
            }
            if (!closed)
                m_diagnostics.report(DiagCode::UnterminatedComment,
                                     SourceSpan{m_sources.locationOf(m_file.id, start), 2},
                                     "block comment has no closing '*/'");
            flags |= kPrecededBySpace;
        } else {
            break;
        }
    }
    if (m_atLineStart) flags |= kAtStartOfLine;
    return flags;
}

Token Lexer::next() {
    uint8_t flags = skipTrivia();
    m_atLineStart = false;
    Token token;
    if (m_pos >= m_text.size()) {
        token = make(TokenKind::EndOfFile, uint32_t(m_text.size()), uint32_t(m_text.size()));
    } else {
        uint32_t start = m_pos;
        char c = m_text[m_pos];
        if (isIdentStart(c)) token = lexIdentifier(start);
        else if (isDigit(c) || (c == '.' && isDigit(peek(1)))) token = lexNumber(start);
        else if (c == '"' || c == '\'') token = lexQuoted(start, c);
        else token = lexPunctuator(start);
    }
    token.flags |= flags;
    return token;
}

std::vector<Token> Lexer::lexAll() {
    std::vector<Token> tokens;
    do tokens.push_back(next());
    while (!tokens.back().is(TokenKind::EndOfFile));
    return tokens;
}

Token Lexer::lexIdentifier(uint32_t start) {
    while (isIdentChar(peek())) ++m_pos;
    return make(TokenKind::Identifier, start, m_pos);
}

Token Lexer::lexNumber(uint32_t start) {
    bool isFloat = false;
    bool malformed = false;
    if (peek() == '0' && (peek(1) == 'x' || peek(1) == 'X')) {
        m_pos += 2;
        uint32_t digits = m_pos;
        while (isHexDigit(peek())) ++m_pos;
        bool any = m_pos != digits;
        // A hexadecimal float (`0x1p-24`, `0x1.8p3`): hex digits, an optional fraction, a binary exponent.
        if (peek() == '.' || peek() == 'p' || peek() == 'P') {
            isFloat = true;
            if (peek() == '.') {
                ++m_pos;
                uint32_t fraction = m_pos;
                while (isHexDigit(peek())) ++m_pos;
                any = any || m_pos != fraction;
            }
            bool exponent = false;
            if (peek() == 'p' || peek() == 'P') {
                ++m_pos;
                if (peek() == '+' || peek() == '-') ++m_pos;
                while (isDigit(peek())) {
                    ++m_pos;
                    exponent = true;
                }
            }
            malformed = !any || !exponent;  // C's rule: the binary exponent is required
        } else {
            malformed = !any;
        }
    } else {
        while (isDigit(peek())) ++m_pos;
        if (peek() == '.') {
            isFloat = true;
            ++m_pos;
            while (isDigit(peek())) ++m_pos;
        }
        if (peek() == 'e' || peek() == 'E') {
            uint32_t save = m_pos;
            ++m_pos;
            if (peek() == '+' || peek() == '-') ++m_pos;
            if (isDigit(peek())) {
                isFloat = true;
                while (isDigit(peek())) ++m_pos;
            } else {
                m_pos = save;
                malformed = true;  // "1e" or "1e+" without exponent digits
                ++m_pos;
            }
        }
    }
    // Suffixes: u/l for integers (any order, as HLSL's 1ul), f/h/l for floats, f/h also make an integer a float.
    if (!malformed) {
        if (!isFloat && (peek() == 'f' || peek() == 'F' || peek() == 'h' || peek() == 'H') &&
            !(m_text.substr(start, 2) == "0x" || m_text.substr(start, 2) == "0X")) {
            isFloat = true;
            ++m_pos;
        } else if (isFloat) {
            if (peek() == 'f' || peek() == 'F' || peek() == 'h' || peek() == 'H' || peek() == 'l' || peek() == 'L') ++m_pos;
        } else {
            while (peek() == 'u' || peek() == 'U' || peek() == 'l' || peek() == 'L') ++m_pos;
        }
    }
    if (isIdentChar(peek()) || malformed) {
        while (isIdentChar(peek())) ++m_pos;
        m_diagnostics.report(DiagCode::MalformedNumber,
                             SourceSpan{m_sources.locationOf(m_file.id, start), m_pos - start},
                             "malformed number '" + std::string(m_text.substr(start, m_pos - start)) + "'");
    }
    return make(isFloat ? TokenKind::FloatLiteral : TokenKind::IntegerLiteral, start, m_pos);
}

Token Lexer::lexQuoted(uint32_t start, char quote) {
    ++m_pos;
    while (m_pos < m_text.size() && m_text[m_pos] != quote && m_text[m_pos] != '\n') {
        if (m_text[m_pos] == '\\' && m_pos + 1 < m_text.size()) ++m_pos;
        ++m_pos;
    }
    if (peek() != quote) {
        m_diagnostics.report(DiagCode::UnterminatedString, SourceSpan{m_sources.locationOf(m_file.id, start), 1},
                             std::string(quote == '"' ? "string" : "character") + " literal has no closing " +
                                 (quote == '"' ? "'\"'" : "\"'\""));
    } else {
        ++m_pos;
    }
    return make(quote == '"' ? TokenKind::StringLiteral : TokenKind::CharLiteral, start, m_pos);
}

Token Lexer::lexPunctuator(uint32_t start) {
    std::string_view rest = m_text.substr(m_pos);
    unsigned char first = static_cast<unsigned char>(rest[0]);
    static const std::vector<Punctuator> kNone;
    const std::vector<Punctuator>& candidates = first < 128 ? punctuators().byFirstChar[first] : kNone;
    for (const Punctuator& p : candidates) {
        if (rest.substr(0, p.spelling.size()) == p.spelling) {
            m_pos += uint32_t(p.spelling.size());
            return make(p.kind, start, m_pos);
        }
    }
    // Not a token: report it once and skip the character (a UTF-8 sequence as a whole).
    uint32_t length = 1;
    unsigned char lead = static_cast<unsigned char>(m_text[m_pos]);
    if (lead >= 0xC0) length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : 2;
    length = std::min<uint32_t>(length, uint32_t(m_text.size()) - m_pos);
    std::string shown;
    if (lead >= 0x20 && lead < 0x7F) shown = "'" + std::string(1, char(lead)) + "'";
    else {
        char hex[8];
        std::snprintf(hex, sizeof(hex), "0x%02X", lead);
        shown = std::string("byte ") + hex;
    }
    m_diagnostics.report(DiagCode::InvalidCharacter, SourceSpan{m_sources.locationOf(m_file.id, start), length},
                         "unexpected character " + shown);
    m_pos += length;
    return make(TokenKind::Invalid, start, m_pos);
}

}  // namespace facet::compiler
