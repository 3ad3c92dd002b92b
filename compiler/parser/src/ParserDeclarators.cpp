// Declarations that start with a type or a declarator keyword: functions and their parameters, variables
// (several declarators, array declarators, semantics, initialisers), constructors, typedef, typealias,
// associatedtype, and Slang's `let` / `var`.
#include "ParserImpl.h"

namespace facet::compiler::detail {

namespace {

void applyPrefix(Decl* decl, const ParserImpl::Prefix& prefix) {
    decl->attributes = prefix.attributes;
    decl->modifiers = prefix.modifiers;
}

void adoptGenerics(GenericParamList* generics, Decl* owner) {
    if (!generics) return;
    for (Decl* param : generics->params) param->parent = owner;
    for (Decl* constraint : generics->constraints) constraint->parent = owner;
}

bool allowsConstructors(DeclContext context) {
    return context == DeclContext::Struct || context == DeclContext::Interface || context == DeclContext::Extension;
}

}  // namespace

void ParserImpl::parseTypedDeclaration(const Container& container, Prefix& prefix, Expr* type) {
    if (atWord("operator")) {
        // An operator overload: the operator's spelling (static text) becomes the name.
        advance();
        SourceLoc nameLoc = peek().loc;
        Identifier name;
        if (at(TokenKind::LParen) && peekAt(1).is(TokenKind::RParen)) {
            advance();
            advance();
            name = Identifier("()", nameLoc);
        } else if (at(TokenKind::LBracket) && peekAt(1).is(TokenKind::RBracket)) {
            advance();
            advance();
            name = Identifier("[]", nameLoc);
        } else if (!punctuatorSpelling(peekKind()).empty() && !at(TokenKind::LParen)) {
            name = Identifier(punctuatorSpelling(advance().kind), nameLoc);
        } else {
            errorExpected(DiagCode::ExpectedName, "an operator");
            return;
        }
        parseFunctionRest(container, prefix, type, name);
        static_cast<FuncDecl*>(m_scratch.back())->isOperator = true;
        return;
    }
    Identifier name = expectName("a name for the declaration");
    if (name.empty()) return;
    if (at(TokenKind::LParen) || at(TokenKind::Less)) return parseFunctionRest(container, prefix, type, name);
    parseVarDeclarators(container, prefix, type, name);
}

void ParserImpl::parseFunctionRest(const Container& container, Prefix& prefix, Expr* type, Identifier name) {
    FuncDecl* func = make<FuncDecl>(prefix.begin);
    applyPrefix(func, prefix);
    func->returnType = type;
    func->name = name;
    func->generics = takePendingGenerics();
    if (at(TokenKind::Less)) func->generics = parseGenericParams(false);
    parseParams(func);
    func->semantics = parseSemantics(false);
    func->generics = parseWhereClauses(func->generics, func->span.begin);
    adoptGenerics(func->generics, func);
    func->body = parseFunctionBody();
    push(finish(func));
    if (container.context == DeclContext::Local)
        reportMisuse(DiagCode::LocalFunction, SourceSpan{name.loc, uint32_t(name.text().size())},
                     "a function cannot be declared inside a function body");
}

void ParserImpl::parseParams(CallableDecl* callable, bool modern) {
    Token open = peek();
    if (!expect(TokenKind::LParen)) return;
    size_t params = mark();
    if (!modern && atWord("void") && peekAt(1).is(TokenKind::RParen)) advance();  // `f(void)`
    if (!at(TokenKind::RParen)) {
        do push(modern ? parseModernParam() : parseParam());
        while (accept(TokenKind::Comma));
    }
    callable->params = popList<ParamDecl>(params);
    for (ParamDecl* param : callable->params) param->parent = callable;
    expectClosing(TokenKind::RParen, open);
    if (atWord("throws")) {
        // `int f() throws MyError`: Slang's error handling, which Facet does not lower yet.
        reportMisuse(DiagCode::NotAvailableYet, peek().span(),
                     "error handling ('throws', 'throw', 'try', 'do ... catch') is not supported yet");
        advance();
        parseType();
    }
}

ParamDecl* ParserImpl::parseParam() {
    Prefix prefix = parsePrefix(true);
    ParamDecl* param = make<ParamDecl>(prefix.begin);
    applyPrefix(param, prefix);
    param->typeExpr = parseType();
    if (param->typeExpr->is<ErrorExpr>()) return finish(param);
    if (atName()) param->name = takeName();  // unnamed in a declaration without body: `f(SurfaceGeometry)`
    param->typeExpr = parseArrayDeclarators(param->typeExpr);
    param->semantics = parseSemantics(false);
    if (accept(TokenKind::Equal)) param->init = parseAssignment();
    return finish(param);
}

ParamDecl* ParserImpl::parseModernParam() {
    Prefix prefix = parsePrefix(true);
    ParamDecl* param = make<ParamDecl>(prefix.begin);
    applyPrefix(param, prefix);
    param->name = expectName("a parameter name");
    if (param->name.empty()) {
        param->typeExpr = makeError();
        return finish(param);
    }
    if (!expect(TokenKind::Colon)) {
        param->typeExpr = makeError();
        return finish(param);
    }
    // `x : inout int`, `x : in out int`: the direction may follow the colon.
    Prefix after = parsePrefix(true);
    if (param->modifiers.empty()) param->modifiers = after.modifiers;
    else param->modifiers.mask |= after.modifiers.mask;
    param->typeExpr = parseArrayDeclarators(parseType());
    if (accept(TokenKind::Equal)) param->init = parseAssignment();
    return finish(param);
}

void ParserImpl::parseFuncDeclaration(const Container& container, Prefix& prefix) {
    advance();  // `func`
    FuncDecl* func = make<FuncDecl>(prefix.begin);
    applyPrefix(func, prefix);
    func->name = takeName();
    func->generics = takePendingGenerics();
    if (at(TokenKind::Less)) func->generics = parseGenericParams(false);
    parseParams(func, true);
    // No result clause means void (the null result type, as the checker reads it).
    if (accept(TokenKind::Arrow)) func->returnType = parseType();
    func->generics = parseWhereClauses(func->generics, func->span.begin);
    adoptGenerics(func->generics, func);
    func->body = parseFunctionBody();
    push(finish(func));
    if (container.context == DeclContext::Local)
        reportMisuse(DiagCode::LocalFunction, SourceSpan{func->name.loc, uint32_t(func->name.text().size())},
                     "a function cannot be declared inside a function body");
}

BlockStmt* ParserImpl::parseFunctionBody() {
    if (at(TokenKind::LBrace)) return parseBlock();
    if (accept(TokenKind::Semicolon)) return nullptr;
    errorExpected(DiagCode::ExpectedToken, "'{' or ';'");
    return nullptr;
}

Expr* ParserImpl::parseArrayDeclarators(Expr* type) {
    if (!at(TokenKind::LBracket)) return type;
    // `T x[2][3]` is, as in C, an array of 2 arrays of 3 T: the last bracket binds to T first.
    std::vector<std::pair<Token, Expr*>> dimensions;
    while (at(TokenKind::LBracket)) {
        Token open = advance();
        Expr* size = nullptr;
        if (!at(TokenKind::RBracket)) {
            uint32_t genericDepth = m_genericDepth;
            m_genericDepth = 0;
            size = parseExpression();
            m_genericDepth = genericDepth;
        }
        expectClosing(TokenKind::RBracket, open);
        dimensions.emplace_back(open, size);
    }
    for (auto it = dimensions.rbegin(); it != dimensions.rend(); ++it) {
        ArrayTypeExpr* array = make<ArrayTypeExpr>(it->first);
        array->element = type;
        array->size = it->second;
        type = finish(array);
    }
    return type;
}

void ParserImpl::parseVarDeclarators(const Container& container, Prefix& prefix, Expr* type, Identifier firstName) {
    bool bitFields = container.context == DeclContext::Struct;
    Identifier name = firstName;
    SourceLoc begin = prefix.begin;
    for (;;) {
        VarDecl* var = make<VarDecl>(begin);
        applyPrefix(var, prefix);
        var->name = name;
        var->typeExpr = parseArrayDeclarators(type);
        var->semantics = parseSemantics(bitFields);
        if (accept(TokenKind::Equal)) var->init = parseAssignment();
        push(finish(var));
        if (!accept(TokenKind::Comma)) break;
        begin = peek().loc;
        name = expectName("a name for the declaration");
        if (name.empty()) return;
    }
    expect(TokenKind::Semicolon);
}

void ParserImpl::parseLetOrVar(const Container& container, Prefix& prefix, VarSyntax syntax) {
    advance();
    VarDecl* var = make<VarDecl>(prefix.begin);
    applyPrefix(var, prefix);
    var->syntax = syntax;
    var->name = expectName("a name for the variable");
    if (var->name.empty()) return;
    if (accept(TokenKind::Colon)) var->typeExpr = parseType();
    if (accept(TokenKind::Equal)) var->init = parseAssignment();
    push(finish(var));
    expect(TokenKind::Semicolon);
}

Decl* ParserImpl::parseTypedef(Prefix& prefix) {
    advance();
    TypeAliasDecl* alias = make<TypeAliasDecl>(prefix.begin);
    applyPrefix(alias, prefix);
    alias->typedefSyntax = true;
    Expr* type = parseType();
    alias->name = expectName("a name for the typedef");
    alias->aliased = parseArrayDeclarators(type);
    expect(TokenKind::Semicolon);
    return finish(alias);
}

Decl* ParserImpl::parseTypeAlias(Prefix& prefix) {
    advance();
    TypeAliasDecl* alias = make<TypeAliasDecl>(prefix.begin);
    applyPrefix(alias, prefix);
    alias->generics = takePendingGenerics();
    alias->name = expectName("a name for the type alias");
    if (at(TokenKind::Less)) alias->generics = parseGenericParams(false);
    adoptGenerics(alias->generics, alias);
    if (expect(TokenKind::Equal))
        alias->aliased = parseType();
    else
        alias->aliased = makeError();
    expect(TokenKind::Semicolon);
    return finish(alias);
}

Decl* ParserImpl::parseAssociatedType(const Container& container, Prefix& prefix) {
    Token keyword = advance();
    AssociatedTypeDecl* assoc = make<AssociatedTypeDecl>(prefix.begin);
    applyPrefix(assoc, prefix);
    assoc->name = expectName("a name for the associated type");
    if (accept(TokenKind::Colon)) assoc->bounds = parseTypeList(true, true);
    assoc->whereClauses = parseWhereClauses(nullptr, assoc->span.begin);
    adoptGenerics(assoc->whereClauses, assoc);
    expect(TokenKind::Semicolon);
    if (container.context != DeclContext::Interface)
        reportMisuse(DiagCode::AssociatedTypeOutsideInterface, keyword.span(),
                     "'associatedtype' is only allowed in an interface");
    return finish(assoc);
}

Decl* ParserImpl::parseProperty(Prefix& prefix) {
    advance();
    PropertyDecl* property = make<PropertyDecl>(prefix.begin);
    applyPrefix(property, prefix);
    if (atName() && (peekAt(1).is(TokenKind::Colon) || peekAt(1).is(TokenKind::LBrace))) {
        property->name = takeName();  // the modern form: `property name : T { ... }`
        if (accept(TokenKind::Colon)) property->typeExpr = parseType();
    } else {
        property->typeExpr = parseType();
        property->name = expectName("a name for the property");
    }
    property->accessors = parseAccessors(property);
    return finish(property);
}

Decl* ParserImpl::parseSubscript(Prefix& prefix) {
    Token word = advance();
    SubscriptDecl* subscript = make<SubscriptDecl>(prefix.begin);
    applyPrefix(subscript, prefix);
    subscript->name = Identifier{word.text, word.loc};
    subscript->generics = takePendingGenerics();
    if (at(TokenKind::Less)) subscript->generics = parseGenericParams(false);
    adoptGenerics(subscript->generics, subscript);
    parseParams(subscript);
    if (expect(TokenKind::Arrow))
        subscript->returnType = parseType();
    else
        subscript->returnType = makeError();
    subscript->accessors = parseAccessors(subscript);
    return finish(subscript);
}

ArenaSpan<AccessorDecl*> ParserImpl::parseAccessors(Decl* owner) {
    if (accept(TokenKind::Semicolon)) return {};
    Token open = peek();
    if (!expect(TokenKind::LBrace)) return {};
    size_t accessors = mark();
    while (!at(TokenKind::RBrace) && !atEnd()) {
        Prefix prefix = parsePrefix(false);
        const Token& word = peek();
        AccessorKind kind;
        if (word.isIdentifier("get"))
            kind = AccessorKind::Get;
        else if (word.isIdentifier("set"))
            kind = AccessorKind::Set;
        else if (word.isIdentifier("ref"))
            kind = AccessorKind::Ref;
        else {
            errorExpected(DiagCode::ExpectedDeclaration, "'get', 'set' or 'ref'");
            skipNestedRemainder();
            if (accept(TokenKind::Semicolon)) continue;
            break;
        }
        AccessorDecl* accessor = make<AccessorDecl>(prefix.begin);
        applyPrefix(accessor, prefix);
        accessor->accessorKind = kind;
        accessor->name = takeName();
        accessor->parent = owner;
        if (at(TokenKind::LParen)) parseParams(accessor);  // `set(uint x)`
        accessor->body = parseFunctionBody();
        push(finish(accessor));
    }
    ArenaSpan<AccessorDecl*> out = popList<AccessorDecl>(accessors);
    expectClosing(TokenKind::RBrace, open);
    return out;
}

Decl* ParserImpl::parseConstructor(const Container& container, Prefix& prefix) {
    Token word = advance();  // `__init`, or the struct's own name
    ConstructorDecl* ctor = make<ConstructorDecl>(prefix.begin);
    applyPrefix(ctor, prefix);
    ctor->name = Identifier{word.text, word.loc};
    ctor->generics = takePendingGenerics();
    if (at(TokenKind::Less)) ctor->generics = parseGenericParams(false);
    parseParams(ctor);
    ctor->generics = parseWhereClauses(ctor->generics, ctor->span.begin);
    adoptGenerics(ctor->generics, ctor);
    ctor->body = parseFunctionBody();
    if (!allowsConstructors(container.context))
        reportMisuse(DiagCode::MisplacedConstructor, word.span(),
                     "'__init' is only allowed in a struct, interface or extension");
    return finish(ctor);
}

}  // namespace facet::compiler::detail
