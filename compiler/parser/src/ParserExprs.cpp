// Expressions with HLSL's precedence and associativity, casts, and generic applications in
// expressions (`f<T>(x)`), which are told from comparisons by speculation and the token that follows.
#include "ParserImpl.h"

namespace facet::compiler::detail {

namespace {

enum Precedence : int {
    kLogicalOr = 1,
    kLogicalAnd,
    kBitOr,
    kBitXor,
    kBitAnd,
    kEquality,
    kRelational,
    kShift,
    kAdditive,
    kMultiplicative
};

bool binaryOpOf(TokenKind kind, bool inGenericArgs, BinaryOp& op, int& precedence) {
    switch (kind) {
        case TokenKind::PipePipe:
            op = BinaryOp::LogicalOr, precedence = kLogicalOr;
            return true;
        case TokenKind::AmpAmp:
            op = BinaryOp::LogicalAnd, precedence = kLogicalAnd;
            return true;
        case TokenKind::Pipe:
            op = BinaryOp::BitOr, precedence = kBitOr;
            return true;
        case TokenKind::Caret:
            op = BinaryOp::BitXor, precedence = kBitXor;
            return true;
        case TokenKind::Amp:
            op = BinaryOp::BitAnd, precedence = kBitAnd;
            return true;
        case TokenKind::EqualEqual:
            op = BinaryOp::Equal, precedence = kEquality;
            return true;
        case TokenKind::BangEqual:
            op = BinaryOp::NotEqual, precedence = kEquality;
            return true;
        case TokenKind::Less:
            op = BinaryOp::Less, precedence = kRelational;
            return true;
        case TokenKind::LessEqual:
            op = BinaryOp::LessEqual, precedence = kRelational;
            return true;
        case TokenKind::GreaterEqual:
            op = BinaryOp::GreaterEqual, precedence = kRelational;
            return true;
        // Inside generic arguments a '>' (or the first half of '>>') closes the list instead.
        case TokenKind::Greater:
            op = BinaryOp::Greater, precedence = kRelational;
            return !inGenericArgs;
        case TokenKind::GreaterGreater:
            op = BinaryOp::Shr, precedence = kShift;
            return !inGenericArgs;
        case TokenKind::LessLess:
            op = BinaryOp::Shl, precedence = kShift;
            return true;
        case TokenKind::Plus:
            op = BinaryOp::Add, precedence = kAdditive;
            return true;
        case TokenKind::Minus:
            op = BinaryOp::Sub, precedence = kAdditive;
            return true;
        case TokenKind::Star:
            op = BinaryOp::Mul, precedence = kMultiplicative;
            return true;
        case TokenKind::Slash:
            op = BinaryOp::Div, precedence = kMultiplicative;
            return true;
        case TokenKind::Percent:
            op = BinaryOp::Mod, precedence = kMultiplicative;
            return true;
        default:
            return false;
    }
}

bool assignOpOf(TokenKind kind, bool inGenericArgs, AssignOp& op) {
    switch (kind) {
        case TokenKind::Equal:
            op = AssignOp::Assign;
            return true;
        case TokenKind::PlusEqual:
            op = AssignOp::Add;
            return true;
        case TokenKind::MinusEqual:
            op = AssignOp::Sub;
            return true;
        case TokenKind::StarEqual:
            op = AssignOp::Mul;
            return true;
        case TokenKind::SlashEqual:
            op = AssignOp::Div;
            return true;
        case TokenKind::PercentEqual:
            op = AssignOp::Mod;
            return true;
        case TokenKind::LessLessEqual:
            op = AssignOp::Shl;
            return true;
        case TokenKind::GreaterGreaterEqual:
            op = AssignOp::Shr;
            return !inGenericArgs;
        case TokenKind::AmpEqual:
            op = AssignOp::BitAnd;
            return true;
        case TokenKind::PipeEqual:
            op = AssignOp::BitOr;
            return true;
        case TokenKind::CaretEqual:
            op = AssignOp::BitXor;
            return true;
        default:
            return false;
    }
}

/// The tokens after which `name<...>` is a generic application rather than a comparison (Slang's set).
bool followsGenericApp(TokenKind kind) {
    switch (kind) {
        case TokenKind::ColonColon:
        case TokenKind::Dot:
        case TokenKind::LParen:
        case TokenKind::RParen:
        case TokenKind::LBracket:
        case TokenKind::RBracket:
        case TokenKind::Colon:
        case TokenKind::Comma:
        case TokenKind::Question:
        case TokenKind::Semicolon:
        case TokenKind::EqualEqual:
        case TokenKind::BangEqual:
        case TokenKind::Greater:
        case TokenKind::GreaterGreater:
        case TokenKind::EndOfFile:
            return true;
        default:
            return false;
    }
}

bool isTypeLike(const Expr* e) {
    switch (e->kind) {
        case NodeKind::NameExpr:
        case NodeKind::MemberExpr:
        case NodeKind::StaticMemberExpr:
        case NodeKind::GenericAppExpr:
        case NodeKind::ThisTypeExpr:
        case NodeKind::IndexExpr:
        case NodeKind::ArrayTypeExpr:
            return true;
        default:
            return false;
    }
}

bool isBuiltinType(const Expr* e) {
    if (auto* name = e->as<NameExpr>()) return isBuiltinTypeName(name->name.text());
    if (auto* app = e->as<GenericAppExpr>()) return isBuiltinType(app->base);
    return false;
}

}  // namespace

Expr* ParserImpl::parseExpression() {
    Expr* lhs = parseAssignment();
    while (at(TokenKind::Comma)) {
        advance();
        BinaryExpr* comma = make<BinaryExpr>(lhs->span.begin);
        comma->op = BinaryOp::Comma;
        comma->lhs = lhs;
        comma->rhs = parseAssignment();
        lhs = finish(comma);
    }
    return lhs;
}

Expr* ParserImpl::parseAssignment() {
    DepthGuard guard(*this);
    if (!guard.ok) {
        ErrorExpr* placeholder = makeError();
        nestingTooDeep();
        return placeholder;
    }
    Expr* lhs = parseConditional();
    AssignOp op;
    if (!assignOpOf(peekKind(), m_genericDepth > 0, op)) return lhs;
    advance();
    AssignExpr* assign = make<AssignExpr>(lhs->span.begin);
    assign->op = op;
    assign->lhs = lhs;
    assign->rhs = parseAssignment();  // right-associative
    return finish(assign);
}

Expr* ParserImpl::parseConditional() {
    Expr* condition = parseBinary(kLogicalOr);
    if (!at(TokenKind::Question)) return condition;
    advance();
    ConditionalExpr* conditional = make<ConditionalExpr>(condition->span.begin);
    conditional->condition = condition;
    conditional->thenExpr = parseAssignment();
    expect(TokenKind::Colon);
    conditional->elseExpr = parseAssignment();  // `a ? b : c ? d : e` nests to the right
    return finish(conditional);
}

Expr* ParserImpl::parseBinary(int minPrecedence) {
    // Precedence climbing: a loop per level, recursion only for a tighter right operand (at most ten deep).
    Expr* lhs = parseUnary();
    for (;;) {
        // Slang's `value is T` and `value as T`, at relational precedence, with a type on the right.
        if (const Token& t = peek();
            t.is(TokenKind::Identifier) && (t.text == "is" || t.text == "as") && kRelational >= minPrecedence) {
            bool isAs = t.text == "as";
            advance();
            TypeTestExpr* test = make<TypeTestExpr>(lhs->span.begin);
            test->value = lhs;
            test->isAs = isAs;
            test->targetType = parseType();
            lhs = finish(test);
            continue;
        }
        BinaryOp op;
        int precedence;
        if (!binaryOpOf(peekKind(), m_genericDepth > 0, op, precedence) || precedence < minPrecedence) return lhs;
        advance();
        BinaryExpr* binary = make<BinaryExpr>(lhs->span.begin);
        binary->op = op;
        binary->lhs = lhs;
        binary->rhs = parseBinary(precedence + 1);
        lhs = finish(binary);
    }
}

Expr* ParserImpl::parseUnary() {
    const Token& t = peek();
    UnaryOp op;
    switch (t.kind) {
        case TokenKind::Plus:
            op = UnaryOp::Plus;
            break;
        case TokenKind::Minus:
            op = UnaryOp::Minus;
            break;
        case TokenKind::Bang:
            op = UnaryOp::Not;
            break;
        case TokenKind::Tilde:
            op = UnaryOp::BitNot;
            break;
        case TokenKind::PlusPlus:
            op = UnaryOp::PreIncrement;
            break;
        case TokenKind::MinusMinus:
            op = UnaryOp::PreDecrement;
            break;
        case TokenKind::LParen:
            return parseParenOrCast();
        default:
            return parsePostfix(parsePrimary());
    }
    DepthGuard guard(*this);
    if (!guard.ok) {
        ErrorExpr* placeholder = makeError();
        nestingTooDeep();
        return placeholder;
    }
    UnaryExpr* unary = make<UnaryExpr>(t);
    advance();
    unary->op = op;
    unary->operand = parseUnary();
    return finish(unary);
}

Expr* ParserImpl::parseParenOrCast() {
    Token open = advance();
    uint32_t genericDepth = m_genericDepth;
    m_genericDepth = 0;
    Expr* inner;
    if (at(TokenKind::RParen)) {
        errorExpected(DiagCode::ExpectedExpression, "an expression");
        inner = makeError();
    } else {
        inner = parseExpression();
    }
    m_genericDepth = genericDepth;
    expectClosing(TokenKind::RParen, open);
    if (isCast(inner)) {
        DepthGuard guard(*this);
        if (!guard.ok) {
            ErrorExpr* placeholder = makeError();
            nestingTooDeep();
            return placeholder;
        }
        CastExpr* cast = make<CastExpr>(open);
        cast->targetType = inner;
        cast->operand = parseUnary();
        return finish(cast);
    }
    ParenExpr* paren = make<ParenExpr>(open);
    paren->inner = inner;
    return parsePostfix(finish(paren));
}

bool ParserImpl::isCast(const Expr* inner) const {
    // `(T)x` cannot be told from `(a)-b` without knowing what T is; like Slang, decide from what follows.
    if (!isTypeLike(inner)) return false;
    const Token& next = peek();
    switch (next.kind) {
        case TokenKind::Identifier: {
            Keyword keyword = keywordOf(next.text);
            return !isReservedWord(next.text) || keyword == Keyword::True || keyword == Keyword::False ||
                   keyword == Keyword::This || keyword == Keyword::ThisType;
        }
        case TokenKind::IntegerLiteral:
        case TokenKind::FloatLiteral:
        case TokenKind::StringLiteral:
        case TokenKind::CharLiteral:
        case TokenKind::Bang:
        case TokenKind::Tilde:
            return true;
        case TokenKind::LParen:
            return isBuiltinType(inner);  // `(float)(x)`; `(f)(x)` stays a call
        case TokenKind::Plus:
        case TokenKind::Minus:
        case TokenKind::PlusPlus:
        case TokenKind::MinusMinus:
            if (isBuiltinType(inner)) return true;
            // A unary operator hugs its operand: `(T) -x` is a cast, `(a) - b` and `(a)-b` are not.
            return next.precededBySpace() && !peekAt(1).precededBySpace();
        default:
            return false;
    }
}

Expr* ParserImpl::parsePostfix(Expr* base) {
    bool afterName = base->is<NameExpr>();
    SourceLoc begin = base->span.begin;
    for (;;) {
        switch (peekKind()) {
            case TokenKind::Arrow:
                // `p->member` dereferences a pointer, which Facet's targets do not have.
                reportMisuse(DiagCode::NotAvailableYet, peek().span(),
                             "pointer dereference ('->') is not supported: Slang generates pointers only for "
                             "SPIR-V, C++ and CUDA, and Facet's targets are GLSL for Vulkan and for OpenGL");
                [[fallthrough]];
            case TokenKind::Dot:
            case TokenKind::ColonColon: {
                bool isStatic = at(TokenKind::ColonColon);
                advance();
                if (!at(TokenKind::Identifier)) {
                    errorExpected(DiagCode::ExpectedName, "a member name");
                    return base;
                }
                if (isStatic) {
                    StaticMemberExpr* member = make<StaticMemberExpr>(begin);
                    member->base = base;
                    member->member = takeName();
                    base = finish(member);
                } else {
                    MemberExpr* member = make<MemberExpr>(begin);
                    member->base = base;
                    if (peek().text == "operator" && peekAt(1).is(TokenKind::LParen) &&
                        peekAt(2).is(TokenKind::RParen)) {
                        // `f.operator()(args)`: the explicit call of a member `operator()`, named "()".
                        SourceLoc at = advance().loc;
                        advance();
                        advance();
                        member->member = Identifier("()", at);
                    } else {
                        member->member = takeName();
                    }
                    base = finish(member);
                }
                afterName = true;
                break;
            }
            case TokenKind::LBracket: {
                Token open = advance();
                IndexExpr* index = make<IndexExpr>(begin);
                index->base = base;
                uint32_t genericDepth = m_genericDepth;
                m_genericDepth = 0;
                if (!at(TokenKind::RBracket)) index->index = parseExpression();
                m_genericDepth = genericDepth;
                expectClosing(TokenKind::RBracket, open);
                base = finish(index);
                afterName = false;
                break;
            }
            case TokenKind::LParen: {
                Token open = advance();
                CallExpr* call = make<CallExpr>(begin);
                call->callee = base;
                uint32_t genericDepth = m_genericDepth;
                m_genericDepth = 0;
                size_t args = mark();
                if (!at(TokenKind::RParen)) {
                    do push(parseAssignment());
                    while (accept(TokenKind::Comma));
                }
                call->args = popList<Expr>(args);
                m_genericDepth = genericDepth;
                expectClosing(TokenKind::RParen, open);
                base = finish(call);
                afterName = false;
                break;
            }
            case TokenKind::PlusPlus:
            case TokenKind::MinusMinus: {
                UnaryExpr* unary = make<UnaryExpr>(begin);
                unary->op = at(TokenKind::PlusPlus) ? UnaryOp::PostIncrement : UnaryOp::PostDecrement;
                advance();
                unary->operand = base;
                base = finish(unary);
                afterName = false;
                break;
            }
            case TokenKind::Less: {
                if (!afterName) return base;
                Expr* app = tryGenericApp(base);
                if (!app) return base;
                base = app;
                afterName = false;
                break;
            }
            default:
                return base;
        }
    }
}

Expr* ParserImpl::tryGenericApp(Expr* base) {
    if (m_split) return nullptr;
    uint32_t position = m_pos;
    uint8_t known = m_genericAt.empty() ? uint8_t(kUnknown) : m_genericAt[position];
    if (known == kNotGeneric) return nullptr;
    // Arguments nested past the nesting limit are parsed as such, so that the limit is what gets reported.
    if (known == kTooDeep) return parseGenericArgs(base);
    State state = save();
    uint32_t failures = beginSpeculation();
    GenericAppExpr* app = parseGenericArgs(base);
    // What remains of a split `>>` can only close an enclosing argument list: at the outermost level,
    // `i < n >> 1` is a comparison with a shift, as in C.
    bool danglingHalf = m_split && at(TokenKind::Greater) && m_genericDepth == 0;
    bool ok = endSpeculation(failures) && followsGenericApp(peekKind()) && !danglingHalf;
    if (ok) {
        commitSpeculation();
        return app;
    }
    restore(state);
    // Whether `<` at a position opens generic arguments does not depend on how it was reached, so the
    // answer is remembered: re-parsing after a failed outer speculation stays linear.
    if (m_genericAt.empty()) m_genericAt.assign(m_count, kUnknown);
    if (takeDepthAbort()) {
        m_genericAt[position] = kTooDeep;
        return parseGenericArgs(base);
    }
    m_genericAt[position] = kNotGeneric;
    return nullptr;
}

}  // namespace facet::compiler::detail
