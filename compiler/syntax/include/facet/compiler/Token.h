#pragma once
// Tokens of the language (the preprocessor's input and the parser's). Keywords are identifiers: HLSL and
// Slang have many contextual ones, so the parser decides what a word means where it stands.
#include <cstdint>
#include <string_view>

#include "facet/compiler/SourceManager.h"

namespace facet::compiler {

// X(Name, spelling) for punctuators; longest spellings are matched first by the lexer.
#define FACET_PUNCTUATORS(X)  \
    X(LParen, "(")            \
    X(RParen, ")")            \
    X(LBracket, "[")          \
    X(RBracket, "]")          \
    X(LBrace, "{")            \
    X(RBrace, "}")            \
    X(Semicolon, ";")         \
    X(Comma, ",")             \
    X(Dot, ".")               \
    X(Ellipsis, "...")        \
    X(Colon, ":")             \
    X(ColonColon, "::")       \
    X(Question, "?")          \
    X(Tilde, "~")             \
    X(Bang, "!")              \
    X(Plus, "+")              \
    X(Minus, "-")             \
    X(Star, "*")              \
    X(Slash, "/")             \
    X(Percent, "%")           \
    X(Amp, "&")               \
    X(Pipe, "|")              \
    X(Caret, "^")             \
    X(Less, "<")              \
    X(Greater, ">")           \
    X(Equal, "=")             \
    X(PlusPlus, "++")         \
    X(MinusMinus, "--")       \
    X(LessLess, "<<")         \
    X(GreaterGreater, ">>")   \
    X(LessEqual, "<=")        \
    X(GreaterEqual, ">=")     \
    X(EqualEqual, "==")       \
    X(BangEqual, "!=")        \
    X(AmpAmp, "&&")           \
    X(PipePipe, "||")         \
    X(PlusEqual, "+=")        \
    X(MinusEqual, "-=")       \
    X(StarEqual, "*=")        \
    X(SlashEqual, "/=")       \
    X(PercentEqual, "%=")     \
    X(AmpEqual, "&=")         \
    X(PipeEqual, "|=")        \
    X(CaretEqual, "^=")       \
    X(LessLessEqual, "<<=")   \
    X(GreaterGreaterEqual, ">>=") \
    X(Arrow, "->")            \
    X(Hash, "#")              \
    X(HashHash, "##")

enum class TokenKind : uint8_t {
    EndOfFile,
    Invalid,        // a character no token starts with (already diagnosed)
    Identifier,
    IntegerLiteral, // text includes any suffix: 0x1Fu, 42l
    FloatLiteral,   // 1.0, .5f, 1e-3h, 2.0l
    StringLiteral,  // "text" with the quotes
    CharLiteral,    // 'c' (only in preprocessor expressions and attributes)
#define FACET_TOKEN_ENUM(name, spelling) name,
    FACET_PUNCTUATORS(FACET_TOKEN_ENUM)
#undef FACET_TOKEN_ENUM
};

/// "identifier", "'('" ...: for messages ("expected ';', found identifier 'foo'").
std::string_view tokenKindName(TokenKind kind);
/// The spelling of a punctuator ("" for other kinds).
std::string_view punctuatorSpelling(TokenKind kind);

enum TokenFlags : uint8_t {
    kAtStartOfLine = 1 << 0,      // first token on its line (preprocessor directives start so)
    kPrecededBySpace = 1 << 1,    // white space or a comment came before it on its line
    kFromMacroExpansion = 1 << 2, // produced by expanding a macro (loc is the expansion site)
};

struct Token {
    TokenKind kind = TokenKind::EndOfFile;
    uint8_t flags = 0;
    SourceLoc loc;          // where it is spelled, or the macro expansion site
    std::string_view text;  // into the file's contents, or storage the preprocessor owns

    bool is(TokenKind k) const { return kind == k; }
    bool isIdentifier(std::string_view name) const { return kind == TokenKind::Identifier && text == name; }
    bool atStartOfLine() const { return flags & kAtStartOfLine; }
    bool precededBySpace() const { return flags & kPrecededBySpace; }
    SourceSpan span() const { return SourceSpan{loc, uint32_t(text.size())}; }
};

}  // namespace facet::compiler
