// Slang syntax outside the ordinary declaration grammar: the brace-delimited declaration groups that declare
// no entity of their own, `__ignored_block { ... }` (its tokens are skipped, nested braces balanced),
// `__transparent_block { ... }` (its members belong to the enclosing scope) and `__file_decl { ... }`
// (members visible in the file that declares them; within one file that is the enclosing scope, so they join
// it as a transparent block does); and the test that tells a pointer declarator `T* p` from a product.
#include "ParserImpl.h"

namespace facet::compiler::detail {

bool ParserImpl::parseBlockDeclaration(const Container& container) {
    const Token& word = peek();
    if (!word.is(TokenKind::Identifier) || !peekAt(1).is(TokenKind::LBrace)) return false;
    bool ignored = word.text == "__ignored_block";
    if (!ignored && word.text != "__transparent_block" && word.text != "__file_decl") return false;
    advance();
    Token open = advance();
    if (ignored) {
        int depth = 1;
        while (!atEnd()) {
            if (at(TokenKind::LBrace)) ++depth;
            if (at(TokenKind::RBrace) && --depth == 0) break;
            advance();
        }
        expectClosing(TokenKind::RBrace, open);
        return true;
    }
    // The members are pushed on the scratch stack of the enclosing member list, so they become its members.
    while (!at(TokenKind::RBrace) && !atEnd()) {
        uint32_t before = m_pos;
        bool splitBefore = m_split;
        parseDeclaration(container);
        if (m_recovering) syncDeclaration();
        if (m_pos == before && m_split == splitBefore) advance();
    }
    expectClosing(TokenKind::RBrace, open);
    return true;
}

bool ParserImpl::pointerDeclaratorFollows() const {
    uint32_t i = 1;
    while (peekAt(i).is(TokenKind::Star)) ++i;  // `T** p`
    if (!peekAt(i).is(TokenKind::Identifier)) return false;
    switch (peekAt(i + 1).kind) {
        case TokenKind::Comma:
        case TokenKind::RParen:
        case TokenKind::Semicolon:
        case TokenKind::Equal:
        case TokenKind::Colon:
        case TokenKind::LBracket:
            return true;
        default:
            return false;
    }
}

}  // namespace facet::compiler::detail
