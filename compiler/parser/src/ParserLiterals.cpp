// Primary expressions: names, `this` and `This`, literals (integers with their values and suffixes, floats,
// booleans, strings, characters), initialiser lists.
#include <algorithm>
#include <charconv>
#include <limits>

#include "ParserImpl.h"

namespace facet::compiler::detail {

namespace {

unsigned digitValue(char c) {
    if (c >= '0' && c <= '9') return unsigned(c - '0');
    if (c >= 'a' && c <= 'f') return unsigned(c - 'a' + 10);
    if (c >= 'A' && c <= 'F') return unsigned(c - 'A' + 10);
    return 99;
}

}  // namespace

Expr* ParserImpl::parsePrimary() {
    const Token& t = peek();
    switch (t.kind) {
        case TokenKind::ColonColon:
            if (peekAt(1).is(TokenKind::Identifier) && !isReservedWord(peekAt(1).text)) {
                // `::f()`, `::NS::T`: a name of the global scope, past anything an enclosing scope declares.
                NameExpr* name = make<NameExpr>(t);
                advance();
                name->global = true;
                name->name = takeName();
                return finish(name);
            }
            errorExpected(DiagCode::ExpectedExpression, "an expression");
            return makeError();
        case TokenKind::Identifier: {
            Keyword keyword = keywordOf(t.text);
            if (keyword == Keyword::True || keyword == Keyword::False) {
                BoolLiteralExpr* literal = make<BoolLiteralExpr>(t);
                literal->value = keyword == Keyword::True;
                advance();
                return finish(literal);
            }
            if (keyword == Keyword::This || keyword == Keyword::ThisType) {
                Expr* expr = keyword == Keyword::This ? static_cast<Expr*>(make<ThisExpr>(t))
                                                      : static_cast<Expr*>(make<ThisTypeExpr>(t));
                advance();
                return finish(expr);
            }
            if (isReservedWord(t.text)) {
                errorExpected(DiagCode::ExpectedExpression, "an expression");
                return makeError();
            }
            NameExpr* name = make<NameExpr>(t);
            name->name = takeName();
            return finish(name);
        }
        case TokenKind::IntegerLiteral:
            return parseIntLiteral();
        case TokenKind::FloatLiteral:
            return parseFloatLiteral();
        case TokenKind::StringLiteral: {
            StringLiteralExpr* literal = make<StringLiteralExpr>(t);
            std::vector<std::string_view> pieces;
            while (at(TokenKind::StringLiteral)) pieces.push_back(advance().text);
            literal->pieces = copyList(pieces);
            return finish(literal);
        }
        case TokenKind::CharLiteral: {
            // Only in attributes and old-style code: its value is the character's code.
            IntLiteralExpr* literal = make<IntLiteralExpr>(t);
            Token token = advance();
            literal->text = token.text;
            std::string_view body = token.text.substr(1, token.text.size() >= 2 ? token.text.size() - 2 : 0);
            if (body.size() >= 2 && body[0] == '\\') {
                switch (body[1]) {
                    case 'n':
                        literal->value = '\n';
                        break;
                    case 't':
                        literal->value = '\t';
                        break;
                    case 'r':
                        literal->value = '\r';
                        break;
                    case '0':
                        literal->value = 0;
                        break;
                    default:
                        literal->value = uint8_t(body[1]);
                        break;
                }
            } else if (!body.empty()) {
                literal->value = uint8_t(body[0]);
            }
            return finish(literal);
        }
        case TokenKind::LBrace:
            return parseInitList();
        case TokenKind::LParen:
            return parseParenOrCast();
        default:
            errorExpected(DiagCode::ExpectedExpression, "an expression");
            return makeError();
    }
}

Expr* ParserImpl::parseInitList() {
    Token open = advance();
    InitListExpr* list = make<InitListExpr>(open);
    uint32_t genericDepth = m_genericDepth;
    m_genericDepth = 0;
    size_t elements = mark();
    while (!at(TokenKind::RBrace) && !atEnd()) {
        push(parseAssignment());
        if (!accept(TokenKind::Comma)) break;  // a trailing comma is allowed
    }
    list->elements = popList<Expr>(elements);
    m_genericDepth = genericDepth;
    expectClosing(TokenKind::RBrace, open);
    return finish(list);
}

Expr* ParserImpl::parseIntLiteral() {
    Token token = advance();
    IntLiteralExpr* literal = make<IntLiteralExpr>(token);
    literal->text = token.text;
    std::string_view digits = token.text;
    size_t end = digits.size();
    while (end > 0 &&
           (digits[end - 1] == 'u' || digits[end - 1] == 'U' || digits[end - 1] == 'l' || digits[end - 1] == 'L'))
        --end;
    literal->suffixLength = uint8_t(std::min<size_t>(digits.size() - end, 255));
    digits = digits.substr(0, end);
    unsigned base = 10;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
        base = 16;
        digits.remove_prefix(2);
    } else if (digits.size() > 1 && digits[0] == '0' &&
               digits.find_first_not_of("01234567") == std::string_view::npos) {
        base = 8;  // C's octal, as HLSL has it
        digits.remove_prefix(1);
    }
    uint64_t value = 0;
    bool overflow = false;
    for (char c : digits) {
        unsigned digit = digitValue(c);
        if (digit >= base) return finish(literal);  // malformed: the lexer has reported it
        if (value > (std::numeric_limits<uint64_t>::max() - digit) / base)
            overflow = true;
        else
            value = value * base + digit;
    }
    if (overflow)
        reportMisuse(DiagCode::IntegerLiteralTooLarge, token.span(),
                     "integer literal '" + std::string(token.text) + "' does not fit in 64 bits");
    literal->value = overflow ? 0 : value;
    return finish(literal);
}

Expr* ParserImpl::parseFloatLiteral() {
    Token token = advance();
    FloatLiteralExpr* literal = make<FloatLiteralExpr>(token);
    literal->text = token.text;
    std::string_view body = token.text;
    if (!body.empty()) {
        char last = char(body.back() | 0x20);
        if (last == 'f' || last == 'h' || last == 'l') {
            literal->suffix = last;
            body.remove_suffix(1);
        }
    }
    double value = 0;
    if (body.size() > 2 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X'))
        std::from_chars(body.data() + 2, body.data() + body.size(), value, std::chars_format::hex);  // `0x1p-24`
    else
        std::from_chars(body.data(), body.data() + body.size(), value);
    literal->value = value;
    return finish(literal);
}

}  // namespace facet::compiler::detail
