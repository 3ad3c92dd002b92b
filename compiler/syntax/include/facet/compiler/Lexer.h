#pragma once
// The lexer: one source file's characters to tokens. Comments and white space are dropped (recorded in token
// flags), a backslash-newline between tokens continues the line (as in multi-line macros), and malformed input (an unknown character, an
// unterminated comment or string, a malformed number) is diagnosed and skipped so lexing always finishes.
#include <string>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Token.h"

namespace facet::compiler {

class Lexer {
public:
    Lexer(const SourceManager& sources, FileId file, DiagnosticSink& diagnostics);

    /// The next token; EndOfFile at the end (and on every later call).
    Token next();
    /// Every token of the file, ending with EndOfFile.
    std::vector<Token> lexAll();

private:
    /// Skips white space and comments; returns the flags the next token gets.
    uint8_t skipTrivia();
    Token lexNumber(uint32_t start);
    Token lexIdentifier(uint32_t start);
    Token lexQuoted(uint32_t start, char quote);
    Token lexPunctuator(uint32_t start);
    Token make(TokenKind kind, uint32_t start, uint32_t end);
    char peek(uint32_t ahead = 0) const;

    const SourceManager& m_sources;
    const SourceFile& m_file;
    DiagnosticSink& m_diagnostics;
    std::string_view m_text;
    uint32_t m_pos = 0;
    bool m_atLineStart = true;
};

}  // namespace facet::compiler
