// The lexer: token kinds and texts, flags, literals with suffixes, continuations and malformed input.
#include <gtest/gtest.h>

#include "facet/compiler/Lexer.h"

namespace facet::compiler {
namespace {

struct Lexed {
    SourceManager sources;
    DiagnosticSink diagnostics;
    std::vector<Token> tokens;
    explicit Lexed(std::string text) {
        FileId file = sources.addFile("t.slang", std::move(text));
        tokens = Lexer(sources, file, diagnostics).lexAll();
    }
    std::string kinds() const {
        std::string out;
        for (const Token& t : tokens) out += std::string(tokenKindName(t.kind)) + " ";
        return out;
    }
};

TEST(Lexer, PunctuatorsTakeTheLongestSpelling) {
    Lexed l("a>>=b>>c->d::e...f");
    ASSERT_EQ(l.tokens.size(), 12u);  // 11 tokens and the end of file
    EXPECT_EQ(l.tokens[1].kind, TokenKind::GreaterGreaterEqual);
    EXPECT_EQ(l.tokens[3].kind, TokenKind::GreaterGreater);
    EXPECT_EQ(l.tokens[5].kind, TokenKind::Arrow);
    EXPECT_EQ(l.tokens[7].kind, TokenKind::ColonColon);
    EXPECT_EQ(l.tokens[9].kind, TokenKind::Ellipsis);
    EXPECT_FALSE(l.diagnostics.hasErrors());
}

TEST(Lexer, NumbersWithSuffixes) {
    Lexed l("1 42u 0x1Fu 7ul 1.0 .5f 2.h 1e-3 3e+2f 1f 2.0l");
    const TokenKind I = TokenKind::IntegerLiteral, F = TokenKind::FloatLiteral;
    const TokenKind expected[] = {I, I, I, I, F, F, F, F, F, F, F};
    for (size_t i = 0; i < std::size(expected); ++i) EXPECT_EQ(l.tokens[i].kind, expected[i]) << l.tokens[i].text;
    EXPECT_EQ(l.tokens[2].text, "0x1Fu");
    EXPECT_EQ(l.tokens[6].text, "2.h");
    EXPECT_FALSE(l.diagnostics.hasErrors());
}

TEST(Lexer, FlagsMarkLineStartsAndSpace) {
    Lexed l("#define A 1\n  x/*c*/y\\\n z");
    EXPECT_TRUE(l.tokens[0].atStartOfLine());   // #
    EXPECT_FALSE(l.tokens[1].atStartOfLine());  // define
    EXPECT_TRUE(l.tokens[4].atStartOfLine());   // x
    EXPECT_TRUE(l.tokens[4].precededBySpace());
    EXPECT_TRUE(l.tokens[5].precededBySpace());  // y after a comment
    EXPECT_FALSE(l.tokens[6].atStartOfLine());   // z: the line was continued
    EXPECT_EQ(l.tokens[6].text, "z");
}

TEST(Lexer, MalformedInputIsDiagnosedAndSkipped) {
    Lexed l("a @ 12abc \"open\nb /* never closed");
    EXPECT_EQ(l.diagnostics.errorCount(), 4u);
    EXPECT_EQ(l.diagnostics.diagnostics()[0].code, DiagCode::InvalidCharacter);
    EXPECT_EQ(l.diagnostics.diagnostics()[1].code, DiagCode::MalformedNumber);
    EXPECT_EQ(l.diagnostics.diagnostics()[2].code, DiagCode::UnterminatedString);
    EXPECT_EQ(l.diagnostics.diagnostics()[3].code, DiagCode::UnterminatedComment);
    EXPECT_EQ(l.tokens.back().kind, TokenKind::EndOfFile);
    PresumedLoc b = l.sources.presume(l.tokens[l.tokens.size() - 2].loc);
    EXPECT_EQ(b.line, 2u);
    EXPECT_EQ(b.column, 1u);
}

TEST(Lexer, StringsAndCharacters) {
    Lexed l(R"("a \"quoted\" string" 'c')");
    EXPECT_EQ(l.tokens[0].kind, TokenKind::StringLiteral);
    EXPECT_EQ(l.tokens[0].text, R"("a \"quoted\" string")");
    EXPECT_EQ(l.tokens[1].kind, TokenKind::CharLiteral);
}

}  // namespace
}  // namespace facet::compiler
