// #if and #elif: the line is macro-expanded (the operand of `defined` excepted), then evaluated as a C integer
// constant expression: every operator of C's constant expressions (unary + - ~ !, * / % + - << >> < > <= >=
// == != & ^ | && || ?: and the comma), in 64 bits, signed unless an operand is unsigned (a `u` suffix, or a
// literal too large for int64), with short-circuiting: division by zero and overflow are diagnosed only
// where an operand is evaluated. Identifiers left after expansion are 0, except `true` and `false`. Shifts by
// a negative count shift the other way; by 64 or more give 0 (or -1 for a negative value shifted right).
// An expression with an error is false.
#include <cstdint>
#include <limits>

#include "PreprocessorImpl.h"

namespace facet::compiler {

namespace {

struct Value {
    uint64_t bits = 0;
    bool isUnsigned = false;
    int64_t s() const { return int64_t(bits); }
    bool truthy() const { return bits != 0; }
};

Value boolean(bool b) { return Value{b ? 1u : 0u, false}; }

int precedence(TokenKind kind) {
    switch (kind) {
        case TokenKind::PipePipe: return 1;
        case TokenKind::AmpAmp: return 2;
        case TokenKind::Pipe: return 3;
        case TokenKind::Caret: return 4;
        case TokenKind::Amp: return 5;
        case TokenKind::EqualEqual:
        case TokenKind::BangEqual: return 6;
        case TokenKind::Less:
        case TokenKind::Greater:
        case TokenKind::LessEqual:
        case TokenKind::GreaterEqual: return 7;
        case TokenKind::LessLess:
        case TokenKind::GreaterGreater: return 8;
        case TokenKind::Plus:
        case TokenKind::Minus: return 9;
        case TokenKind::Star:
        case TokenKind::Slash:
        case TokenKind::Percent: return 10;
        default: return 0;
    }
}

int digitValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

class Evaluator {
public:
    Evaluator(Preprocessor::Impl& pp, const std::vector<Token>& tokens, const Token& directive)
        : m_pp(pp), m_tokens(tokens), m_directive(directive), m_name("#" + std::string(directive.text)) {
        m_end.kind = TokenKind::EndOfFile;
        if (!tokens.empty()) {
            const Token& last = tokens.back();
            m_end.loc = (last.flags & kFromMacroExpansion) ? last.loc : last.loc.advanced(uint32_t(last.text.size()));
        } else {
            m_end.loc = directive.loc.advanced(uint32_t(directive.text.size()));
        }
    }

    bool evaluate() {
        if (m_tokens.empty()) {
            fail(DiagCode::InvalidIfExpression, m_directive.span(), m_name + " has no expression");
            return false;
        }
        Value v = parseComma(true);
        if (!m_failed && m_pos < m_tokens.size())
            fail(m_tokens[m_pos], "expected an operator before " + pp::quoted(m_tokens[m_pos]) + " in " + m_name);
        return !m_failed && v.truthy();
    }

private:
    /// Counts nesting; past the limit the expression fails with E0193.
    struct Nesting {
        explicit Nesting(Evaluator& e) : evaluator(e) {
            ok = ++e.m_depth <= e.m_pp.options.maxExpressionDepth;
            if (!ok && !e.m_failed)
                e.fail(DiagCode::IfExpressionDepthLimit, e.peek().span(),
                       e.m_name + " expression nested too deeply (limit " +
                           std::to_string(e.m_pp.options.maxExpressionDepth) + ")");
            if (!ok) e.m_failed = true;
        }
        ~Nesting() { --evaluator.m_depth; }
        Evaluator& evaluator;
        bool ok;
    };

    const Token& peek() const { return m_pos < m_tokens.size() ? m_tokens[m_pos] : m_end; }

    void fail(DiagCode code, SourceSpan at, std::string message) {
        if (!m_failed) m_pp.diagnostics.report(code, at, std::move(message));
        m_failed = true;
    }
    void fail(const Token& at, std::string message) {
        fail(DiagCode::InvalidIfExpression, at.span(), std::move(message));
    }
    void overflow(const Token& at) {
        if (m_overflowReported) return;
        m_overflowReported = true;
        m_pp.diagnostics.report(DiagCode::IfIntegerOverflow, at.span(), "integer overflow in " + m_name + " expression");
    }

    bool expect(TokenKind kind, std::string_view what) {
        if (peek().kind == kind) {
            ++m_pos;
            return true;
        }
        fail(peek(), "expected " + std::string(what) + " in " + m_name + ", found " + pp::quoted(peek()));
        return false;
    }

    Value parseComma(bool eval) {
        Value v = parseTernary(eval);
        while (!m_failed && peek().kind == TokenKind::Comma) {
            ++m_pos;
            v = parseTernary(eval);
        }
        return v;
    }

    Value parseTernary(bool eval) {
        Value condition = parseBinary(1, eval);
        if (m_failed || peek().kind != TokenKind::Question) return condition;
        ++m_pos;
        Nesting nesting(*this);  // each ?: nests its branches one level deeper
        if (!nesting.ok) return {};
        Value a = parseComma(eval && condition.truthy());
        if (m_failed || !expect(TokenKind::Colon, "':'")) return {};
        Value b = parseTernary(eval && !condition.truthy());
        Value result = condition.truthy() ? a : b;
        result.isUnsigned = a.isUnsigned || b.isUnsigned;
        return result;
    }

    Value parseBinary(int minPrecedence, bool eval) {
        Value lhs = parseUnary(eval);
        for (;;) {
            if (m_failed) return {};
            const Token& op = peek();
            int prec = precedence(op.kind);
            if (prec == 0 || prec < minPrecedence) return lhs;
            ++m_pos;
            if (op.kind == TokenKind::AmpAmp || op.kind == TokenKind::PipePipe) {
                bool left = lhs.truthy();
                bool isAnd = op.kind == TokenKind::AmpAmp;
                Value rhs = parseBinary(prec + 1, eval && (isAnd ? left : !left));
                lhs = boolean(isAnd ? left && rhs.truthy() : left || rhs.truthy());
                continue;
            }
            Value rhs = parseBinary(prec + 1, eval);
            if (m_failed) return {};
            lhs = apply(op, lhs, rhs, eval);
        }
    }

    Value apply(const Token& op, Value l, Value r, bool eval) {
        const bool u = l.isUnsigned || r.isUnsigned;
        int64_t result = 0;
        switch (op.kind) {
            case TokenKind::Star:
                if (!u && eval && __builtin_mul_overflow(l.s(), r.s(), &result)) overflow(op);
                return {l.bits * r.bits, u};
            case TokenKind::Plus:
                if (!u && eval && __builtin_add_overflow(l.s(), r.s(), &result)) overflow(op);
                return {l.bits + r.bits, u};
            case TokenKind::Minus:
                if (!u && eval && __builtin_sub_overflow(l.s(), r.s(), &result)) overflow(op);
                return {l.bits - r.bits, u};
            case TokenKind::Slash:
            case TokenKind::Percent: {
                const bool divide = op.kind == TokenKind::Slash;
                if (r.bits == 0) {
                    if (eval)
                        fail(DiagCode::IfDivisionByZero, op.span(),
                             std::string(divide ? "division" : "remainder") + " by zero in " + m_name);
                    return {0, u};
                }
                if (u) return {divide ? l.bits / r.bits : l.bits % r.bits, true};
                if (l.s() == std::numeric_limits<int64_t>::min() && r.s() == -1) {
                    if (eval) overflow(op);
                    return {divide ? l.bits : 0, false};
                }
                return {uint64_t(divide ? l.s() / r.s() : l.s() % r.s()), false};
            }
            case TokenKind::LessLess:
            case TokenKind::GreaterGreater: return shift(op.kind == TokenKind::LessLess, l, r);
            case TokenKind::Less: return boolean(u ? l.bits < r.bits : l.s() < r.s());
            case TokenKind::Greater: return boolean(u ? l.bits > r.bits : l.s() > r.s());
            case TokenKind::LessEqual: return boolean(u ? l.bits <= r.bits : l.s() <= r.s());
            case TokenKind::GreaterEqual: return boolean(u ? l.bits >= r.bits : l.s() >= r.s());
            case TokenKind::EqualEqual: return boolean(l.bits == r.bits);
            case TokenKind::BangEqual: return boolean(l.bits != r.bits);
            case TokenKind::Amp: return {l.bits & r.bits, u};
            case TokenKind::Caret: return {l.bits ^ r.bits, u};
            case TokenKind::Pipe: return {l.bits | r.bits, u};
            default: return {};
        }
    }

    static Value shift(bool left, Value l, Value r) {
        int64_t count = r.isUnsigned ? (r.bits > 64 ? 64 : int64_t(r.bits)) : r.s();
        if (count < 0) {
            left = !left;
            count = count < -64 ? 64 : -count;
        }
        if (count >= 64) {
            if (left || l.isUnsigned || l.s() >= 0) return {0, l.isUnsigned};
            return {~uint64_t(0), false};
        }
        if (left) return {l.bits << count, l.isUnsigned};
        if (l.isUnsigned) return {l.bits >> count, true};
        return {uint64_t(l.s() >> count), false};
    }

    Value parseUnary(bool eval) {
        const Token& op = peek();
        if (op.kind != TokenKind::Plus && op.kind != TokenKind::Minus && op.kind != TokenKind::Tilde &&
            op.kind != TokenKind::Bang)
            return parsePrimary(eval);
        Nesting nesting(*this);  // each unary operator is one level
        if (!nesting.ok) return {};
        switch (op.kind) {
            case TokenKind::Plus: ++m_pos; return parseUnary(eval);
            case TokenKind::Minus: {
                ++m_pos;
                Value v = parseUnary(eval);
                if (!v.isUnsigned && v.s() == std::numeric_limits<int64_t>::min() && eval && !m_failed) overflow(op);
                v.bits = 0 - v.bits;
                return v;
            }
            case TokenKind::Tilde: {
                ++m_pos;
                Value v = parseUnary(eval);
                v.bits = ~v.bits;
                return v;
            }
            case TokenKind::Bang: {
                ++m_pos;
                return boolean(!parseUnary(eval).truthy());
            }
            default: return {};
        }
    }

    Value parsePrimary(bool eval) {
        const Token& t = peek();
        switch (t.kind) {
            case TokenKind::IntegerLiteral: ++m_pos; return integer(t);
            case TokenKind::CharLiteral: ++m_pos; return character(t);
            case TokenKind::Identifier:
                ++m_pos;
                if (t.text == "defined") return defined();
                return boolean(t.text == "true");  // any other identifier (false included) is 0
            case TokenKind::LParen: {
                ++m_pos;
                Nesting nesting(*this);  // each parenthesis is one level
                if (!nesting.ok) return {};
                Value v = parseComma(eval);
                if (!m_failed) expect(TokenKind::RParen, "')'");
                return v;
            }
            case TokenKind::FloatLiteral:
                fail(t, "floating-point literal " + pp::quoted(t) + " in " + m_name + "; only integers are allowed");
                return {};
            case TokenKind::StringLiteral: fail(t, "string literal in " + m_name); return {};
            case TokenKind::EndOfFile: fail(t, "expected an expression at the end of " + m_name); return {};
            default: fail(t, "expected an expression in " + m_name + ", found " + pp::quoted(t)); return {};
        }
    }

    Value defined() {
        bool paren = peek().kind == TokenKind::LParen;
        if (paren) ++m_pos;
        const Token& name = peek();
        if (name.kind != TokenKind::Identifier) {
            fail(name, "expected a macro name after 'defined', found " + pp::quoted(name));
            return {};
        }
        ++m_pos;
        if (paren && !expect(TokenKind::RParen, "')' after 'defined(" + std::string(name.text) + "'")) return {};
        return boolean(m_pp.isDefined(name.text));
    }

    Value integer(const Token& t) {
        std::string_view s = t.text;
        size_t i = 0;
        uint64_t base = 10;
        if (s.size() > 1 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
            base = 16;
            i = 2;
        } else if (s.size() > 1 && s[0] == '0') {
            base = 8;
        }
        const size_t digitsStart = i;
        uint64_t value = 0;
        bool tooLarge = false;
        for (; i < s.size(); ++i) {
            int d = digitValue(s[i]);
            if (d < 0 || (base != 16 && d >= 10)) break;
            if (base == 8 && d >= 8) {
                fail(t, "invalid digit '" + std::string(1, s[i]) + "' in octal literal " + pp::quoted(t));
                return {};
            }
            if (value > (std::numeric_limits<uint64_t>::max() - uint64_t(d)) / base) tooLarge = true;
            value = value * base + uint64_t(d);
        }
        std::string_view suffix = s.substr(i);
        int us = 0, ls = 0;
        for (char c : suffix) {
            if (c == 'u' || c == 'U') ++us;
            else if (c == 'l' || c == 'L') ++ls;
            else us = 99;
        }
        if (i == digitsStart || us > 1 || ls > 2) {
            fail(t, "invalid integer literal " + pp::quoted(t) + " in " + m_name);
            return {};
        }
        if (tooLarge) {
            fail(t, "integer literal " + pp::quoted(t) + " is too large for 64 bits");
            return {};
        }
        return {value, us == 1 || value > uint64_t(std::numeric_limits<int64_t>::max())};
    }

    Value character(const Token& t) {
        std::string_view s = t.text;
        if (s.size() < 2 || s.back() != '\'') {
            m_failed = true;  // unterminated: the lexer has reported it
            return {};
        }
        std::string_view body = s.substr(1, s.size() - 2);
        if (body.empty()) {
            fail(t, "empty character literal in " + m_name);
            return {};
        }
        uint64_t value = 0;
        for (size_t i = 0; i < body.size();) {
            uint64_t c = static_cast<unsigned char>(body[i++]);
            if (c == '\\' && i < body.size()) {
                char e = body[i++];
                switch (e) {
                    case 'n': c = '\n'; break;
                    case 't': c = '\t'; break;
                    case 'r': c = '\r'; break;
                    case 'a': c = '\a'; break;
                    case 'b': c = '\b'; break;
                    case 'f': c = '\f'; break;
                    case 'v': c = '\v'; break;
                    case 'x':
                        c = 0;
                        while (i < body.size() && digitValue(body[i]) >= 0) c = (c << 4) | uint64_t(digitValue(body[i++]));
                        break;
                    default:
                        if (e >= '0' && e <= '7') {
                            c = uint64_t(e - '0');
                            for (int n = 0; n < 2 && i < body.size() && body[i] >= '0' && body[i] <= '7'; ++n)
                                c = c * 8 + uint64_t(body[i++] - '0');
                        } else {
                            c = static_cast<unsigned char>(e);  // \\ \' \" \? and anything else: itself
                        }
                }
            }
            value = (value << 8) | (c & 0xFF);
        }
        return {value, false};
    }

    Preprocessor::Impl& m_pp;
    const std::vector<Token>& m_tokens;
    const Token& m_directive;
    std::string m_name;  // "#if" or "#elif"
    Token m_end;         // what peek() gives past the last token
    size_t m_pos = 0;
    uint32_t m_depth = 0;
    bool m_failed = false;
    bool m_overflowReported = false;
};

}  // namespace

bool Preprocessor::Impl::evaluateCondition(const Token& name, const std::vector<Token>& tokens) {
    std::vector<Token> expanded = takeVector();
    expandLine(tokens, expanded, true);
    bool value = Evaluator(*this, expanded, name).evaluate();
    recycle(std::move(expanded));
    return value;
}

}  // namespace facet::compiler
