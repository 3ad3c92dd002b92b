// Types (written as expressions, parsed here in type positions where `<` always opens generic arguments),
// generic parameter lists and where clauses, attributes, modifiers and semantics.
#include "ParserImpl.h"

namespace facet::compiler::detail {

namespace {

/// Any identifier (register names like `b0` and attribute names are not checked against keywords).
Identifier anyIdentifier(ParserImpl& p, std::string_view what) {
    if (p.at(TokenKind::Identifier)) return p.takeName();
    p.errorExpected(DiagCode::ExpectedName, what);
    return {};
}

}  // namespace

Expr* ParserImpl::parseType() {
    const Token& first = peek();
    Expr* type;
    if (first.is(TokenKind::Identifier) && keywordOf(first.text) == Keyword::ThisType) {
        type = make<ThisTypeExpr>(first);
        advance();
        finish(type);
    } else if (atName()) {
        NameExpr* name = make<NameExpr>(first);
        name->name = takeName();
        type = finish(name);
    } else {
        errorExpected(DiagCode::ExpectedType, "a type");
        return makeError();
    }
    SourceLoc begin = type->span.begin;
    for (;;) {
        TokenKind k = peekKind();
        if (k == TokenKind::Less) {
            type = parseGenericArgs(type);
        } else if ((k == TokenKind::Dot || k == TokenKind::ColonColon) && !m_split &&
                   peekAt(1).is(TokenKind::Identifier)) {
            advance();
            if (k == TokenKind::Dot) {
                MemberExpr* member = make<MemberExpr>(begin);
                member->base = type;
                member->member = takeName();
                type = finish(member);
            } else {
                StaticMemberExpr* member = make<StaticMemberExpr>(begin);
                member->base = type;
                member->member = takeName();
                type = finish(member);
            }
        } else if (k == TokenKind::LBracket) {
            Token open = advance();
            ArrayTypeExpr* array = make<ArrayTypeExpr>(begin);
            array->element = type;
            if (!at(TokenKind::RBracket)) {
                uint32_t genericDepth = m_genericDepth;
                m_genericDepth = 0;
                array->size = parseExpression();
                m_genericDepth = genericDepth;
            }
            expectClosing(TokenKind::RBracket, open);
            type = finish(array);
        } else if (k == TokenKind::Star && pointerDeclaratorFollows()) {
            // `T* p`: Slang has pointers only on SPIR-V, C++ and CUDA, none of which Facet targets.
            Token star = advance();
            reportMisuse(DiagCode::NotAvailableYet, star.span(),
                         "pointer types ('T*') are not supported: Slang generates pointers only for SPIR-V, C++ "
                         "and CUDA, and Facet's targets are GLSL for Vulkan and for OpenGL");
        } else {
            break;
        }
    }
    return type;
}

GenericAppExpr* ParserImpl::parseGenericArgs(Expr* base) {
    GenericAppExpr* app = make<GenericAppExpr>(base->span.begin);
    app->base = base;
    advance();  // '<'
    ++m_genericDepth;
    size_t args = mark();
    if (!at(TokenKind::Greater) && !at(TokenKind::GreaterGreater)) {
        size_t index = 0;
        do {
            // `unorm float4`: the element modifier of a texture or typed buffer, kept beside the argument.
            if ((atWord("unorm") || atWord("snorm")) && peekAt(1).is(TokenKind::Identifier)) {
                if (index < 16) app->argNorms |= (atWord("unorm") ? 1u : 2u) << (2 * index);
                advance();
            }
            push(parseAssignment());
            ++index;
        } while (accept(TokenKind::Comma));
    }
    --m_genericDepth;
    app->args = popList<Expr>(args);
    expectGenericClose();
    return finish(app);
}

GenericParamList* ParserImpl::parseGenericParams(bool prefixSyntax) {
    GenericParamList* generics = make<GenericParamList>(peek());
    generics->prefixSyntax = prefixSyntax;
    advance();  // '<'
    ++m_genericDepth;
    size_t params = mark();
    if (!at(TokenKind::Greater)) {
        do {
            if (Decl* param = parseGenericParam()) push(param);
        } while (accept(TokenKind::Comma));
    }
    --m_genericDepth;
    generics->params = popList<Decl>(params);
    expectGenericClose();
    return finish(generics);
}

Decl* ParserImpl::parseGenericParam() {
    const Token& first = peek();
    if (first.isIdentifier("let")) {
        GenericValueParamDecl* param = make<GenericValueParamDecl>(first);
        advance();
        param->name = expectName("a name for the generic value parameter");
        if (accept(TokenKind::Colon)) param->typeExpr = parseType();
        if (accept(TokenKind::Equal)) param->defaultValue = parseAssignment();
        return finish(param);
    }
    if (first.isIdentifier("typename") && peekAt(1).is(TokenKind::Identifier)) advance();
    if (first.isIdentifier("each") && peekAt(1).is(TokenKind::Identifier)) {
        // `each T`: a type pack; reported, then parsed as an ordinary parameter so the rest still parses.
        reportMisuse(DiagCode::NotAvailableYet, first.span(), "variadic generic parameters ('each T') are not supported yet");
        advance();
    }
    if (!atName()) {
        errorExpected(DiagCode::ExpectedName, "a generic parameter");
        return nullptr;
    }
    switch (peekAt(1).kind) {
        case TokenKind::Colon:
        case TokenKind::Comma:
        case TokenKind::Greater:
        case TokenKind::GreaterGreater:
        case TokenKind::Equal: {
            GenericTypeParamDecl* param = make<GenericTypeParamDecl>(first);
            param->name = takeName();
            if (accept(TokenKind::Colon)) param->bounds = parseTypeList(true, false);
            if (accept(TokenKind::Equal)) param->defaultType = parseType();
            return finish(param);
        }
        default: {
            // The C-style value parameter: `int N`, `bool hasNormal`, `uint N = 4`.
            GenericValueParamDecl* param = make<GenericValueParamDecl>(first);
            param->typeExpr = parseType();
            param->name = expectName("a name for the generic value parameter");
            if (accept(TokenKind::Equal)) param->defaultValue = parseAssignment();
            return finish(param);
        }
    }
}

GenericParamList* ParserImpl::parseWhereClauses(GenericParamList* generics, SourceLoc begin) {
    if (!atWord("where")) return generics;
    size_t constraints = mark();
    while (atWord("where")) {
        advance();
        Expr* subject = nullptr;
        if (atWord("optional") && peekAt(1).is(TokenKind::Identifier)) {
            // `where optional T : IFoo` (with `T is IFoo` tests in the body): parsed as a plain constraint,
            // reported, so it never compiles to code that assumes the conformance.
            reportMisuse(DiagCode::NotAvailableYet, peek().span(), "optional conformances ('where optional') are not supported yet");
            advance();
        }
        do {
            const Token& first = peek();
            Expr* type = parseType();
            Expr* bound;
            if (accept(TokenKind::EqualEqual)) {
                // `where T.A == int`: a type equality (one per clause).
                GenericConstraintDecl* constraint = make<GenericConstraintDecl>(first);
                constraint->subject = type;
                constraint->bound = parseType();
                constraint->isEquality = true;
                push(finish(constraint));
                subject = nullptr;
                continue;
            }
            if (accept(TokenKind::Colon)) {
                subject = type;
                bound = parseType();
            } else if (subject) {
                bound = type;  // `where T : IA, IB`: another bound of the same subject
            } else {
                expect(TokenKind::Colon);
                break;
            }
            for (;;) {
                GenericConstraintDecl* constraint = make<GenericConstraintDecl>(first);
                constraint->subject = subject;
                constraint->bound = bound;
                push(finish(constraint));
                if (!accept(TokenKind::Amp)) break;
                bound = parseType();
            }
        } while (accept(TokenKind::Comma));
    }
    ArenaSpan<GenericConstraintDecl*> added = popList<GenericConstraintDecl>(constraints);
    if (!generics) generics = make<GenericParamList>(begin);
    std::vector<GenericConstraintDecl*> all(generics->constraints.begin(), generics->constraints.end());
    all.insert(all.end(), added.begin(), added.end());
    generics->constraints = copyList(all);
    return generics;
}

ParserImpl::Prefix ParserImpl::parsePrefix(bool parameter) {
    Prefix prefix;
    prefix.begin = peek().loc;
    size_t attributes = mark();
    std::vector<WrittenModifier> written;
    for (;;) {
        const Token& t = peek();
        if (t.is(TokenKind::LBracket)) {
            parseAttributeGroup();
            continue;
        }
        if (t.is(TokenKind::Identifier) && t.text == "layout" && peekAt(1).is(TokenKind::LParen)) {
            parseLayoutQualifiers(prefix, written);
            continue;
        }
        ModifierKind kind;
        // A modifier word is one only before another word (the type, or another modifier): `sample`,
        // `linear`, `point` ... stay usable as names.
        if (t.is(TokenKind::Identifier) && modifierFromSpelling(t.text, kind) &&
            (parameter || !isParameterOnlyModifier(kind)) && peekAt(1).is(TokenKind::Identifier)) {
            written.push_back({kind, t.loc});
            prefix.modifiers.mask |= uint64_t(1) << unsigned(kind);
            advance();
            continue;
        }
        break;
    }
    prefix.attributes = popList<Attribute>(attributes);
    prefix.modifiers.written = copyList(written);
    return prefix;
}

void ParserImpl::parseLayoutQualifiers(Prefix& prefix, std::vector<WrittenModifier>& written) {
    // GLSL-style `layout(...)` as Slang accepts it: `binding`, `set`, `location`, `index` and `push_constant`
    // become the `[[vk::...]]` attributes they mean, `row_major` / `column_major` the modifiers; any other
    // qualifier changes the code in ways Facet does not follow, and is a located E0002.
    advance();  // layout
    Token open = advance();
    while (!at(TokenKind::RParen) && !at(TokenKind::EndOfFile)) {
        const Token& word = peek();
        Attribute* attribute = make<Attribute>(word);
        attribute->name = anyIdentifier(*this, "a layout qualifier");
        attribute->scope = Identifier("vk", word.loc);
        const std::string_view name = attribute->name.text();
        Expr* value = nullptr;
        if (accept(TokenKind::Equal)) value = parseAssignment();
        if (name == "row_major" || name == "column_major") {
            ModifierKind kind = name == "row_major" ? ModifierKind::RowMajor : ModifierKind::ColumnMajor;
            written.push_back({kind, word.loc});
            prefix.modifiers.mask |= uint64_t(1) << unsigned(kind);
        } else if (name == "binding" || name == "set" || name == "location" || name == "index" ||
                   name == "push_constant") {
            if ((name == "push_constant") != (value == nullptr))
                error(DiagCode::ExpectedToken, word.span(),
                      name == "push_constant" ? "'push_constant' takes no value" : "expected '=' and a value after '" + std::string(name) + "'");
            size_t args = mark();
            if (value) push(value);
            attribute->args = popList<Expr>(args);
            push(finish(attribute));
        } else {
            error(DiagCode::NotAvailableYet, word.span(),
                  "the layout qualifier '" + std::string(name) + "' is not supported yet");
        }
        if (!accept(TokenKind::Comma)) break;
    }
    expectClosing(TokenKind::RParen, open);
}

ArenaSpan<Attribute*> ParserImpl::parseAttributes() {
    size_t attributes = mark();
    while (at(TokenKind::LBracket)) parseAttributeGroup();
    return popList<Attribute>(attributes);
}

void ParserImpl::parseAttributeGroup() {
    Token open = advance();  // '['
    bool doubled = at(TokenKind::LBracket);
    Token inner = doubled ? advance() : open;
    do push(parseAttribute());
    while (accept(TokenKind::Comma));
    if (doubled) expectClosing(TokenKind::RBracket, inner);
    expectClosing(TokenKind::RBracket, open);
}

Attribute* ParserImpl::parseAttribute() {
    Attribute* attribute = make<Attribute>(peek());
    attribute->name = anyIdentifier(*this, "an attribute name");
    if (at(TokenKind::ColonColon) && peekAt(1).is(TokenKind::Identifier)) {
        advance();
        attribute->scope = attribute->name;
        attribute->name = takeName();
    }
    if (at(TokenKind::LParen)) {
        Token open = advance();
        uint32_t genericDepth = m_genericDepth;
        m_genericDepth = 0;
        size_t args = mark();
        if (!at(TokenKind::RParen)) {
            do push(parseAssignment());
            while (accept(TokenKind::Comma));
        }
        attribute->args = popList<Expr>(args);
        m_genericDepth = genericDepth;
        expectClosing(TokenKind::RParen, open);
    }
    return finish(attribute);
}

ArenaSpan<Semantic*> ParserImpl::parseSemantics(bool allowBitField) {
    size_t semantics = mark();
    while (at(TokenKind::Colon) && !m_split) {
        const Token& next = peekAt(1);
        if (next.is(TokenKind::Identifier)) {
            advance();  // ':'
            Semantic* semantic = make<Semantic>(peek());
            Token word = advance();
            bool isRegister = word.text == "register";
            if ((isRegister || word.text == "packoffset") && at(TokenKind::LParen)) {
                Token open = advance();
                if (isRegister) {
                    semantic->semanticKind = SemanticKind::Register;
                    Identifier first = anyIdentifier(*this, "a register name");
                    semantic->name = first;
                    if (accept(TokenKind::Comma)) {
                        Identifier second = anyIdentifier(*this, "a register name or space");
                        if (second.text().substr(0, 5) == "space") {
                            semantic->space = second;
                        } else {
                            semantic->profile = first;  // `register(ps_5_0, b0[, space1])`
                            semantic->name = second;
                            if (accept(TokenKind::Comma)) semantic->space = anyIdentifier(*this, "a register space");
                        }
                    }
                } else {
                    semantic->semanticKind = SemanticKind::PackOffset;
                    semantic->name = anyIdentifier(*this, "a constant register");
                    if (accept(TokenKind::Dot)) semantic->component = anyIdentifier(*this, "a component");
                }
                expectClosing(TokenKind::RParen, open);
            } else {
                semantic->name = Identifier{word.text, word.loc};
            }
            push(finish(semantic));
        } else if (next.is(TokenKind::IntegerLiteral) && allowBitField) {
            advance();  // ':'
            Semantic* semantic = make<Semantic>(peek());
            semantic->semanticKind = SemanticKind::BitField;
            semantic->bitWidth = parseIntLiteral();
            push(finish(semantic));
        } else {
            break;
        }
    }
    return popList<Semantic>(semantics);
}

ArenaSpan<Expr*> ParserImpl::parseTypeList(bool allowAmpersand, bool allowComma) {
    size_t types = mark();
    do push(parseType());
    while ((allowComma && accept(TokenKind::Comma)) || (allowAmpersand && accept(TokenKind::Amp)));
    return popList<Expr>(types);
}

}  // namespace facet::compiler::detail
