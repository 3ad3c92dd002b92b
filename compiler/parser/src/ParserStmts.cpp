// Statements. A statement that starts with a name is a declaration when the tokens read as `Type name`
// (Slang's rule: speculatively parse a type, then look for a name), otherwise an expression statement.
#include "ParserImpl.h"

namespace facet::compiler::detail {

Stmt* ParserImpl::parseStatement() {
    DepthGuard guard(*this);
    if (!guard.ok) {
        EmptyStmt* placeholder = make<EmptyStmt>(peek());
        nestingTooDeep();
        return placeholder;
    }
    ArenaSpan<Attribute*> attributes = parseAttributes();
    if (atName() && peekAt(1).is(TokenKind::Colon) && !peekAt(2).is(TokenKind::Colon)) {
        // `outer: for (...)`: a label, which only a breakable statement may carry (Slang's rule).
        Token name = advance();
        advance();
        Stmt* labeled = parseStatement();
        if (labeled->is<ForStmt>() || labeled->is<WhileStmt>() || labeled->is<DoWhileStmt>() ||
            labeled->is<SwitchStmt>()) {
            labeled->label = Identifier(name.text, name.loc);
        } else {
            reportMisuse(DiagCode::LabelNotOnBreakable, name.span(),
                         "the label '" + std::string(name.text) + "' must be followed by a loop or switch statement");
        }
        if (!attributes.empty()) labeled->attributes = attributes;
        return labeled;
    }
    const Token& t = peek();
    Stmt* stmt = nullptr;
    switch (t.kind) {
        case TokenKind::LBrace:
            stmt = parseBlock();
            break;
        case TokenKind::Semicolon:
            stmt = make<EmptyStmt>(t);
            advance();
            finish(stmt);
            break;
        case TokenKind::Identifier: {
            switch (keywordOf(t.text)) {
                case Keyword::If:
                    stmt = parseIf();
                    break;
                case Keyword::For:
                    stmt = parseFor();
                    break;
                case Keyword::While:
                    stmt = parseWhile();
                    break;
                case Keyword::Do:
                    stmt = parseDoWhile();
                    break;
                case Keyword::Switch:
                    stmt = parseSwitch();
                    break;
                case Keyword::Break:
                case Keyword::Continue:
                case Keyword::Discard: {
                    Keyword keyword = keywordOf(t.text);
                    stmt = keyword == Keyword::Break      ? static_cast<Stmt*>(make<BreakStmt>(t))
                           : keyword == Keyword::Continue ? static_cast<Stmt*>(make<ContinueStmt>(t))
                                                          : static_cast<Stmt*>(make<DiscardStmt>(t));
                    advance();
                    if (keyword == Keyword::Break && atName()) {  // `break outer;`
                        Token target = advance();
                        static_cast<BreakStmt*>(stmt)->target = Identifier(target.text, target.loc);
                    }
                    expect(TokenKind::Semicolon);
                    finish(stmt);
                    break;
                }
                case Keyword::Return: {
                    ReturnStmt* ret = make<ReturnStmt>(t);
                    advance();
                    if (!at(TokenKind::Semicolon)) ret->value = parseExpression();
                    expect(TokenKind::Semicolon);
                    stmt = finish(ret);
                    break;
                }
                case Keyword::Case:
                case Keyword::Default: {
                    Token label = advance();
                    reportMisuse(DiagCode::LabelOutsideSwitch, label.span(),
                                 "'" + std::string(label.text) + "' label outside of a switch statement");
                    if (label.text == "case") parseExpression();
                    expect(TokenKind::Colon);
                    stmt = finish(make<EmptyStmt>(label));
                    break;
                }
                case Keyword::Else: {
                    Token word = advance();
                    reportMisuse(DiagCode::ElseWithoutIf, word.span(), "'else' without a matching 'if'");
                    stmt = parseStatement();
                    break;
                }
                default:
                    stmt = parseDeclOrExpressionStatement();
                    break;
            }
            break;
        }
        default:
            stmt = parseDeclOrExpressionStatement();
            break;
    }
    if (!attributes.empty()) stmt->attributes = attributes;
    return stmt;
}

bool ParserImpl::atLocalDeclarationStart() {
    const Token& t = peek();
    if (!t.is(TokenKind::Identifier)) return false;
    if (startsDeclarationKeyword(keywordOf(t.text))) return true;
    if (keywordOf(t.text) == Keyword::Func && peekAt(1).is(TokenKind::Identifier) &&
        (peekAt(2).is(TokenKind::LParen) || peekAt(2).is(TokenKind::Less)))
        return true;  // a local `func` declaration (diagnosed as a local function)
    ModifierKind modifier;
    return modifierFromSpelling(t.text, modifier) && !isParameterOnlyModifier(modifier) &&
           peekAt(1).is(TokenKind::Identifier);
}

Stmt* ParserImpl::parseDeclOrExpressionStatement() {
    const Token& t = peek();
    SourceLoc begin = t.loc;
    if (atLocalDeclarationStart()) {
        DeclStmt* stmt = make<DeclStmt>(t);
        size_t decls = mark();
        parseDeclaration(Container{DeclContext::Local, nullptr, {}});
        stmt->decls = popList<Decl>(decls);
        return finish(stmt);
    }
    if (t.is(TokenKind::Identifier) && (!isReservedWord(t.text) || keywordOf(t.text) == Keyword::ThisType)) {
        // `T x`, `A<B> c`, `M.Pattern p`, `float3 v[2]`: a type followed by a name. `a < b`, `f(x)`, `v.x = 1`
        // are not, and parse again as expressions.
        State state = save();
        uint32_t failures = beginSpeculation();
        Expr* type = parseType();
        bool isDeclaration = endSpeculation(failures) && atName();
        if (!isDeclaration && takeDepthAbort()) {
            // Too deep to tell: parse it as the declaration it starts like, which reports the limit.
            restore(state);
            type = parseType();
            isDeclaration = true;
        }
        if (isDeclaration) {
            commitSpeculation();
            Prefix prefix;
            prefix.begin = begin;
            return parseLocalDeclaration(prefix, type, begin);
        }
        restore(state);
    }
    ExprStmt* stmt = make<ExprStmt>(t);
    stmt->expr = parseExpression();
    expect(TokenKind::Semicolon);
    return finish(stmt);
}

Stmt* ParserImpl::parseLocalDeclaration(Prefix& prefix, Expr* type, SourceLoc begin) {
    DeclStmt* stmt = make<DeclStmt>(begin);
    size_t decls = mark();
    parseTypedDeclaration(Container{DeclContext::Local, nullptr, {}}, prefix, type);
    stmt->decls = popList<Decl>(decls);
    return finish(stmt);
}

BlockStmt* ParserImpl::parseBlock() {
    Token open = peek();
    BlockStmt* block = make<BlockStmt>(open);
    if (!expect(TokenKind::LBrace)) return finish(block);
    size_t stmts = mark();
    while (!at(TokenKind::RBrace) && !atEnd()) {
        uint32_t before = m_pos;
        bool splitBefore = m_split;
        push(parseStatement());
        if (m_recovering) syncStatement();
        if (m_pos == before && m_split == splitBefore) advance();
    }
    block->stmts = popList<Stmt>(stmts);
    expectClosing(TokenKind::RBrace, open);
    return finish(block);
}

Expr* ParserImpl::parseParenthesizedCondition() {
    Token open = peek();
    if (!expect(TokenKind::LParen)) return makeError();
    Expr* condition = parseExpression();
    expectClosing(TokenKind::RParen, open);
    return condition;
}

VarDecl* ParserImpl::parseIfLetBinding() {
    Token open = advance();  // `(`
    advance();               // `let` / `var`
    VarDecl* var = make<VarDecl>(peek().span().begin);
    var->syntax = VarSyntax::Let;
    var->name = expectName("a name for the variable");
    if (expect(TokenKind::Equal)) var->init = parseExpression();
    else var->init = makeError();
    expectClosing(TokenKind::RParen, open);
    return finish(var);
}

Stmt* ParserImpl::parseIf() {
    // `else if` chains are parsed in a loop, so a long chain does not count as nesting.
    IfStmt* head = nullptr;
    IfStmt* last = nullptr;
    for (;;) {
        IfStmt* stmt = make<IfStmt>(advance());  // `if`
        if (at(TokenKind::LParen) && (peekAt(1).isIdentifier("let") || peekAt(1).isIdentifier("var")))
            stmt->binding = parseIfLetBinding();
        else
            stmt->condition = parseParenthesizedCondition();
        stmt->thenStmt = parseStatement();
        if (last)
            last->elseStmt = stmt;
        else
            head = stmt;
        last = stmt;
        if (!atWord("else")) break;
        advance();
        if (atWord("if")) continue;
        stmt->elseStmt = parseStatement();
        break;
    }
    for (IfStmt* s = head; s; s = s->elseStmt ? s->elseStmt->as<IfStmt>() : nullptr) finish(s);
    return head;
}

Stmt* ParserImpl::parseFor() {
    ForStmt* stmt = make<ForStmt>(advance());
    Token open = peek();
    if (!expect(TokenKind::LParen)) {
        stmt->body = parseStatement();
        return finish(stmt);
    }
    if (!accept(TokenKind::Semicolon)) stmt->init = parseDeclOrExpressionStatement();
    if (!at(TokenKind::Semicolon)) stmt->condition = parseExpression();
    expect(TokenKind::Semicolon);
    if (!at(TokenKind::RParen)) stmt->step = parseExpression();
    expectClosing(TokenKind::RParen, open);
    stmt->body = parseStatement();
    return finish(stmt);
}

Stmt* ParserImpl::parseWhile() {
    WhileStmt* stmt = make<WhileStmt>(advance());
    stmt->condition = parseParenthesizedCondition();
    stmt->body = parseStatement();
    return finish(stmt);
}

Stmt* ParserImpl::parseDoWhile() {
    DoWhileStmt* stmt = make<DoWhileStmt>(advance());
    stmt->body = parseStatement();
    if (!atWord("while")) {
        errorExpected(DiagCode::ExpectedToken, "'while'");
        stmt->condition = makeError();
        return finish(stmt);
    }
    advance();
    stmt->condition = parseParenthesizedCondition();
    expect(TokenKind::Semicolon);
    return finish(stmt);
}

Stmt* ParserImpl::parseSwitch() {
    SwitchStmt* stmt = make<SwitchStmt>(advance());
    stmt->condition = parseParenthesizedCondition();
    if (!at(TokenKind::LBrace)) {
        errorExpected(DiagCode::ExpectedToken, "'{'");
        return finish(stmt);
    }
    Token brace = advance();
    // The scratch stack holds the cases; the open case's statements sit above it until the next label.
    size_t cases = mark();
    CaseStmt* current = nullptr;
    size_t body = 0;
    SourceSpan defaultLabel{};
    bool reportedStray = false;
    auto closeCase = [&] {
        if (!current) return;
        current->body = popList<Stmt>(body);
        finish(current);
    };
    while (!at(TokenKind::RBrace) && !atEnd()) {
        const Token& t = peek();
        if (t.isIdentifier("case") || t.isIdentifier("default")) {
            closeCase();
            Token label = advance();
            CaseStmt* c = make<CaseStmt>(label);
            if (label.text == "case") {
                c->value = parseExpression();
            } else {
                if (defaultLabel.begin.valid()) {
                    if (Diagnostic* d = reportMisuse(DiagCode::DuplicateDefault, label.span(),
                                                     "a switch statement has more than one 'default' label"))
                        d->note(defaultLabel, "the first 'default' label is here");
                }
                defaultLabel = label.span();
            }
            expect(TokenKind::Colon);
            if (m_recovering) syncStatement();
            push(c);
            body = mark();
            current = c;
            continue;
        }
        uint32_t before = m_pos;
        bool splitBefore = m_split;
        Token first = peek();
        Stmt* s = parseStatement();
        if (current) {
            push(s);
        } else if (!reportedStray) {
            reportedStray = true;
            reportMisuse(DiagCode::StatementBeforeCase, first.span(),
                         "a statement in a switch must follow a 'case' or 'default' label");
        }
        if (m_recovering) syncStatement();
        if (m_pos == before && m_split == splitBefore) advance();
    }
    closeCase();
    stmt->cases = popList<CaseStmt>(cases);
    expectClosing(TokenKind::RBrace, brace);
    return finish(stmt);
}

}  // namespace facet::compiler::detail
