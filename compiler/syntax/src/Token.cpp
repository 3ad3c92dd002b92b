#include "facet/compiler/Token.h"

namespace facet::compiler {

std::string_view punctuatorSpelling(TokenKind kind) {
    switch (kind) {
#define FACET_TOKEN_SPELLING(name, spelling) \
    case TokenKind::name: return spelling;
        FACET_PUNCTUATORS(FACET_TOKEN_SPELLING)
#undef FACET_TOKEN_SPELLING
        default: return "";
    }
}

std::string_view tokenKindName(TokenKind kind) {
    switch (kind) {
        case TokenKind::EndOfFile: return "end of file";
        case TokenKind::Invalid: return "invalid token";
        case TokenKind::Identifier: return "identifier";
        case TokenKind::IntegerLiteral: return "integer literal";
        case TokenKind::FloatLiteral: return "floating-point literal";
        case TokenKind::StringLiteral: return "string literal";
        case TokenKind::CharLiteral: return "character literal";
#define FACET_TOKEN_NAME(name, spelling) \
    case TokenKind::name: return "'" spelling "'";
        FACET_PUNCTUATORS(FACET_TOKEN_NAME)
#undef FACET_TOKEN_NAME
    }
    return "token";
}

}  // namespace facet::compiler
