// Declarations with bodies and the dispatch on the word that starts a declaration: struct, interface,
// extension, enum, cbuffer, namespace, and the module-level references (module, import, implementing ...).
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

std::string_view contextWord(Keyword keyword) {
    switch (keyword) {
        case Keyword::Module:
            return "'module'";
        case Keyword::Implementing:
            return "'implementing'";
        case Keyword::Include:
            return "'__include'";
        case Keyword::LegacyImport:
            return "'__import'";
        default:
            return "'import'";
    }
}

}  // namespace

void ParserImpl::parseDeclaration(const Container& container) {
    DepthGuard guard(*this);
    if (!guard.ok) return nestingTooDeep();
    Prefix prefix = parsePrefix(false);
    parseDeclarationAfterPrefix(container, prefix);
}

void ParserImpl::parseDeclarationAfterPrefix(const Container& container, Prefix& prefix) {
    const Token& t = peek();
    if (t.is(TokenKind::Semicolon) && prefix.empty()) {
        advance();  // an empty declaration
        return;
    }
    if (t.is(TokenKind::ColonColon) && peekAt(1).is(TokenKind::Identifier)) {
        Expr* type = parseType();  // `::NS::T f()`: a type named from the global scope
        if (type->is<ErrorExpr>()) return;
        return parseTypedDeclaration(container, prefix, type);
    }
    if (!t.is(TokenKind::Identifier)) {
        errorExpected(DiagCode::ExpectedDeclaration, "a declaration");
        return;
    }
    if (prefix.empty() && parseBlockDeclaration(container)) return;
    Keyword keyword = keywordOf(t.text);
    Decl* decl = nullptr;
    switch (keyword) {
        case Keyword::Struct:
        case Keyword::Class:
            decl = parseStruct(container, prefix);
            break;
        case Keyword::Interface:
            decl = parseInterface(container, prefix);
            break;
        case Keyword::Extension:
            decl = parseExtension(container, prefix);
            break;
        case Keyword::Enum:
            decl = parseEnum(container, prefix);
            break;
        case Keyword::CBuffer:
        case Keyword::TBuffer:
            decl = parseCBuffer(container, prefix);
            break;
        case Keyword::Namespace:
            decl = parseNamespace(container, prefix);
            break;
        case Keyword::Typedef:
            decl = parseTypedef(prefix);
            break;
        case Keyword::Typealias:
            decl = parseTypeAlias(prefix);
            break;
        case Keyword::AssociatedType:
            decl = parseAssociatedType(container, prefix);
            break;
        case Keyword::Init:
            decl = parseConstructor(container, prefix);
            break;
        case Keyword::Subscript:
            decl = parseSubscript(prefix);
            break;
        case Keyword::Property:
            // `property` starts a property only before a name or a type; otherwise it is a name.
            if (peekAt(1).is(TokenKind::Identifier)) {
                decl = parseProperty(prefix);
                break;
            }
            return parseTypedDeclaration(container, prefix, parseType());
        case Keyword::Import:
        case Keyword::LegacyImport:
        case Keyword::Implementing:
        case Keyword::Include:
        case Keyword::Using:
            decl = parseModuleReference(container, prefix, keyword);
            break;
        case Keyword::Module:
            // `module name;`: otherwise `module` is an ordinary name.
            if (peekAt(1).is(TokenKind::Identifier) || peekAt(1).is(TokenKind::StringLiteral)) {
                TokenKind after = peekAt(2).kind;
                if (after == TokenKind::Semicolon || after == TokenKind::Dot ||
                    peekAt(1).is(TokenKind::StringLiteral)) {
                    decl = parseModuleReference(container, prefix, keyword);
                    break;
                }
            }
            return parseTypedDeclaration(container, prefix, parseType());
        case Keyword::Func:
            // `func name(` or `func name<` declares a function; otherwise `func` is an ordinary name.
            if (peekAt(1).is(TokenKind::Identifier) && (peekAt(2).is(TokenKind::LParen) || peekAt(2).is(TokenKind::Less)))
                return parseFuncDeclaration(container, prefix);
            return parseTypedDeclaration(container, prefix, parseType());
        case Keyword::Let:
        case Keyword::Var:
            return parseLetOrVar(container, prefix, keyword == Keyword::Let ? VarSyntax::Let : VarSyntax::Var);
        case Keyword::Generic: {
            Token word = advance();
            if (!at(TokenKind::Less)) {
                expect(TokenKind::Less);
                return;
            }
            GenericParamList* generics = parseGenericParams(true);
            m_pendingGenerics = generics;
            Prefix more = parsePrefix(false);
            if (!more.attributes.empty()) prefix.attributes = more.attributes;
            if (!more.modifiers.empty()) prefix.modifiers = more.modifiers;
            parseDeclarationAfterPrefix(container, prefix);
            if (m_pendingGenerics == generics) {
                m_pendingGenerics = nullptr;
                reportMisuse(DiagCode::GenericWithoutDeclaration, word.span(),
                             "'__generic<...>' must be followed by a struct, interface, extension, function or "
                             "typealias declaration");
            }
            return;
        }
        default: {
            // `type_param T : IFoo;`: a global generic type parameter (Slang's), a specialization parameter
            // of every program made from the module. `type_param` is an ordinary name anywhere else.
            if (t.isIdentifier("type_param") && peekAt(1).is(TokenKind::Identifier) &&
                (container.context == DeclContext::Module || container.context == DeclContext::Namespace) &&
                (peekAt(2).is(TokenKind::Colon) || peekAt(2).is(TokenKind::Semicolon))) {
                advance();
                decl = parseGenericParam();
                expect(TokenKind::Semicolon);
                break;
            }
            if (container.context == DeclContext::Struct && !container.structName.empty() &&
                t.text == container.structName && peekAt(1).is(TokenKind::LParen)) {
                decl = parseConstructor(container, prefix);  // `S(int a) { ... }` inside struct S
                break;
            }
            if (keyword != Keyword::ThisType && isReservedWord(t.text)) {
                errorExpected(DiagCode::ExpectedDeclaration, "a declaration");
                return;
            }
            Expr* type = parseType();
            if (type->is<ErrorExpr>()) return;
            return parseTypedDeclaration(container, prefix, type);
        }
    }
    if (decl) push(decl);
}

ArenaSpan<Decl*> ParserImpl::parseMembers(const Container& container, const Token& openBrace) {
    size_t members = mark();
    while (!at(TokenKind::RBrace) && !atEnd()) {
        uint32_t before = m_pos;
        bool splitBefore = m_split;
        parseDeclaration(container);
        if (m_recovering) syncDeclaration();
        if (m_pos == before && m_split == splitBefore) advance();
    }
    expectClosing(TokenKind::RBrace, openBrace);
    ArenaSpan<Decl*> out = popList<Decl>(members);
    setParents(out, container.decl);
    return out;
}

void ParserImpl::parseAggregateRest(AggregateDecl* decl, DeclContext bodyContext, std::string_view structName) {
    if (accept(TokenKind::Colon)) decl->bases = parseTypeList(false, true);
    decl->generics = parseWhereClauses(decl->generics, decl->span.begin);
    adoptGenerics(decl->generics, decl);
    if (at(TokenKind::LBrace)) {
        Token open = advance();
        Container inner{bodyContext, decl, structName};
        decl->members = parseMembers(inner, open);
        accept(TokenKind::Semicolon);
    } else if (accept(TokenKind::Semicolon)) {
        decl->hasBody = false;
    } else {
        errorExpected(DiagCode::ExpectedToken, "'{'");
    }
    finish(decl);
}

Decl* ParserImpl::parseStruct(const Container& container, Prefix& prefix) {
    Token keyword = advance();
    StructDecl* decl = make<StructDecl>(prefix.begin);
    applyPrefix(decl, prefix);
    decl->isClass = keyword.text == "class";
    decl->generics = takePendingGenerics();
    decl->name = expectName(decl->isClass ? "a name for the class" : "a name for the struct");
    if (at(TokenKind::Less)) decl->generics = parseGenericParams(false);
    parseAggregateRest(decl, DeclContext::Struct, decl->name.text());
    return decl;
}

Decl* ParserImpl::parseInterface(const Container& container, Prefix& prefix) {
    advance();
    InterfaceDecl* decl = make<InterfaceDecl>(prefix.begin);
    applyPrefix(decl, prefix);
    decl->generics = takePendingGenerics();
    decl->name = expectName("a name for the interface");
    if (at(TokenKind::Less)) decl->generics = parseGenericParams(false);
    parseAggregateRest(decl, DeclContext::Interface, {});
    return decl;
}

Decl* ParserImpl::parseExtension(const Container& container, Prefix& prefix) {
    advance();
    ExtensionDecl* decl = make<ExtensionDecl>(prefix.begin);
    applyPrefix(decl, prefix);
    decl->generics = takePendingGenerics();
    if (at(TokenKind::Less)) decl->generics = parseGenericParams(false);  // `extension<T : IFoo> Target`
    decl->targetType = parseType();
    parseAggregateRest(decl, DeclContext::Extension, {});
    return decl;
}

Decl* ParserImpl::parseEnum(const Container& container, Prefix& prefix) {
    advance();
    EnumDecl* decl = make<EnumDecl>(prefix.begin);
    applyPrefix(decl, prefix);
    if ((atWord("class") || atWord("struct")) && peekAt(1).is(TokenKind::Identifier)) {
        advance();
        decl->isClass = true;
    }
    decl->name = expectName("a name for the enum");
    if (accept(TokenKind::Colon)) decl->bases = parseTypeList(false, true);
    if (!at(TokenKind::LBrace)) {
        if (accept(TokenKind::Semicolon))
            decl->hasBody = false;
        else
            errorExpected(DiagCode::ExpectedToken, "'{'");
        return finish(decl);
    }
    Token open = advance();
    size_t cases = mark();
    while (!at(TokenKind::RBrace) && !atEnd()) {
        EnumCaseDecl* enumCase = make<EnumCaseDecl>(peek());
        enumCase->name = expectName("an enum case");
        if (enumCase->name.empty()) {
            skipNestedRemainder();  // to the closing brace (or a stray ';', skipped below)
            if (accept(TokenKind::Semicolon)) continue;
            break;
        }
        if (accept(TokenKind::Equal)) enumCase->value = parseAssignment();
        push(finish(enumCase));
        if (!accept(TokenKind::Comma)) break;
    }
    expectClosing(TokenKind::RBrace, open);
    accept(TokenKind::Semicolon);
    decl->members = popList<Decl>(cases);
    setParents(decl->members, decl);
    return finish(decl);
}

Decl* ParserImpl::parseCBuffer(const Container& container, Prefix& prefix) {
    Token keyword = advance();
    CBufferDecl* decl = make<CBufferDecl>(prefix.begin);
    applyPrefix(decl, prefix);
    decl->isTBuffer = keyword.text == "tbuffer";
    decl->name = expectName("a name for the constant buffer");
    decl->semantics = parseSemantics(false);
    if (!at(TokenKind::LBrace)) {
        errorExpected(DiagCode::ExpectedToken, "'{'");
        return finish(decl);
    }
    Token open = advance();
    Container inner{DeclContext::CBuffer, decl, {}};
    decl->members = parseMembers(inner, open);
    accept(TokenKind::Semicolon);
    return finish(decl);
}

Decl* ParserImpl::parseNamespace(const Container& container, Prefix& prefix) {
    advance();
    // `namespace a.b { }` and `namespace a::b { }` are `namespace a { namespace b { } }`.
    std::vector<NamespaceDecl*> chain;
    NamespaceDecl* outer = make<NamespaceDecl>(prefix.begin);
    applyPrefix(outer, prefix);
    outer->name = expectName("a namespace name");
    chain.push_back(outer);
    while ((at(TokenKind::Dot) || at(TokenKind::ColonColon)) && peekAt(1).is(TokenKind::Identifier)) {
        advance();
        NamespaceDecl* inner = make<NamespaceDecl>(peek());
        inner->name = takeName();
        chain.push_back(inner);
    }
    if (!at(TokenKind::LBrace)) {
        errorExpected(DiagCode::ExpectedToken, "'{'");
    } else {
        Token open = advance();
        Container inner{DeclContext::Namespace, chain.back(), {}};
        chain.back()->members = parseMembers(inner, open);
    }
    for (size_t i = chain.size() - 1; i > 0; --i) {
        Decl* child = chain[i];
        chain[i - 1]->members = m_context.copy(&child, 1);
        chain[i]->parent = chain[i - 1];
        finish(chain[i]);
    }
    return finish(outer);
}

Decl* ParserImpl::parseModuleReference(const Container& container, Prefix& prefix, Keyword keyword) {
    Token word = advance();
    ModuleReferenceDecl* decl;
    switch (keyword) {
        case Keyword::Module:
            decl = make<ModuleNameDecl>(prefix.begin);
            break;
        case Keyword::Implementing:
            decl = make<ImplementingDecl>(prefix.begin);
            break;
        case Keyword::Include:
            decl = make<IncludeDecl>(prefix.begin);
            break;
        case Keyword::Using:
            decl = make<UsingDecl>(prefix.begin);
            break;
        default: {
            ImportDecl* import = make<ImportDecl>(prefix.begin);
            import->legacySyntax = keyword == Keyword::LegacyImport;
            decl = import;
            break;
        }
    }
    applyPrefix(decl, prefix);
    if (keyword == Keyword::Using && atWord("namespace")) advance();
    if (at(TokenKind::StringLiteral)) {
        Token file = advance();
        std::string_view text = file.text;
        decl->fileName = text.size() >= 2 && text.back() == '"' ? text.substr(1, text.size() - 2) : text.substr(1);
    } else {
        std::vector<Identifier> path;
        Identifier first = expectName("a module name");
        if (!first.empty()) path.push_back(first);
        while (!first.empty() && (at(TokenKind::Dot) || at(TokenKind::ColonColon)) &&
               peekAt(1).is(TokenKind::Identifier)) {
            advance();
            path.push_back(takeName());
        }
        decl->path = copyList(path);
    }
    expect(TokenKind::Semicolon);
    finish(decl);

    if (keyword != Keyword::Using && container.context != DeclContext::Module) {
        reportMisuse(DiagCode::NotAtModuleScope, word.span(),
                     std::string(contextWord(keyword)) + " declarations are only allowed at module scope");
    } else if (keyword == Keyword::Module && m_firstDeclaration.begin.valid()) {
        if (Diagnostic* d = reportMisuse(DiagCode::ModuleDeclarationNotFirst, word.span(),
                                         "'module' must be the first declaration of the file"))
            d->note(m_firstDeclaration, "the first declaration is here");
    }
    return decl;
}

}  // namespace facet::compiler::detail
