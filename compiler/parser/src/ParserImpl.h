#pragma once
// The parser's internals, shared by its source files: Parser.cpp (tokens, diagnostics, recovery, the module),
// ParserDecls.cpp (declarations with bodies), ParserDeclarators.cpp (functions, variables, aliases),
// ParserTypes.cpp (types, generics, attributes, modifiers, semantics), ParserStmts.cpp, ParserExprs.cpp
// (operators), ParserLiterals.cpp (primary expressions) and ParserKeywords.cpp (words, line locator).
#include <string>
#include <string_view>
#include <vector>

#include "facet/compiler/Parser.h"

namespace facet::compiler::detail {

using namespace ast;

/// The words the parser treats specially where they stand. `reserved` ones cannot be names.
enum class Keyword : uint8_t {
    None,
    If,
    Else,
    For,
    While,
    Do,
    Switch,
    Case,
    Default,
    Break,
    Continue,
    Return,
    Discard,
    Struct,
    Class,
    Interface,
    Extension,
    Enum,
    Typedef,
    Typealias,
    AssociatedType,
    Namespace,
    CBuffer,
    TBuffer,
    Import,
    LegacyImport,
    Module,
    Implementing,
    Include,
    Generic,
    Init,
    Using,
    Let,
    Var,
    Where,
    Typename,
    True,
    False,
    This,
    ThisType,
    Operator,
    Property,
    Subscript,
    Func,
};
Keyword keywordOf(std::string_view word);
/// Keywords (and the storage modifiers static, const, in ...) that cannot be used as names.
bool isReservedWord(std::string_view word);
/// Keywords that start a declaration wherever a statement or declaration may start (struct, typedef, let ...).
bool startsDeclarationKeyword(Keyword keyword);

/// Where a declaration stands; decides what it may be.
enum class DeclContext : uint8_t { Module, Namespace, Struct, Interface, Extension, CBuffer, Local };

/// A resolver from locations to line and column that is fast for the mostly increasing locations of a parse.
class LineLocator {
public:
    explicit LineLocator(const SourceManager& sources) : m_sources(sources) {}
    void locate(SourceLoc loc, uint32_t& line, uint32_t& column);

private:
    const SourceManager& m_sources;
    const SourceFile* m_file = nullptr;
    uint32_t m_lineIndex = 0;
    uint32_t m_lineBegin = 0;  // global offsets of the cached line: [begin, end)
    uint32_t m_lineEnd = 0;
};

class ParserImpl {
public:
    ParserImpl(const std::vector<Token>& tokens, const SourceManager& sources, DiagnosticSink& diagnostics,
               AstContext& context);

    ModuleDecl* parseModule();
    Expr* parseStandaloneExpression();
    uint32_t maxDepth = Parser::kDefaultMaxNestingDepth;

    // ---- Tokens (Parser.cpp) ----------------------------------------------------------------------
    const Token& peek() const { return m_split ? m_splitToken : m_tokens[m_pos]; }
    /// The token `ahead` places after the current one (1 = the next).
    const Token& peekAt(uint32_t ahead) const {
        uint32_t i = m_pos + ahead;
        return i < m_count ? m_tokens[i] : m_tokens[m_count - 1];
    }
    TokenKind peekKind() const { return peek().kind; }
    bool at(TokenKind kind) const { return peek().kind == kind; }
    bool atEnd() const { return peek().kind == TokenKind::EndOfFile; }
    bool atWord(std::string_view word) const { return peek().isIdentifier(word); }
    Token advance();
    bool accept(TokenKind kind) {
        if (!at(kind)) return false;
        advance();
        return true;
    }
    bool acceptWord(std::string_view word) {
        if (!atWord(word)) return false;
        advance();
        return true;
    }
    /// Consumes a token of `kind`, or reports "expected X, found Y" and consumes nothing.
    bool expect(TokenKind kind);
    /// Consumes `closer`, or reports it missing with a note at `opener` (E0208 at the end of the file).
    bool expectClosing(TokenKind closer, const Token& opener);
    /// Consumes the `>` closing a generic list, splitting `>>`, `>>=` and `>=`.
    bool expectGenericClose();
    /// A name (an identifier that is not a reserved word); an empty Identifier after reporting E0205.
    Identifier expectName(std::string_view what);
    bool atName() const { return at(TokenKind::Identifier) && !isReservedWord(peek().text); }
    Identifier takeName() {
        Token t = advance();
        return Identifier{t.text, t.loc};
    }

    // ---- Parser state, speculation and diagnostics (Parser.cpp) -------------------------------------
    struct State {
        uint32_t pos;
        bool split;
        Token splitToken;
        uint32_t prevEnd;
        size_t scratch;
        bool recovering;
        size_t deferred;
    };
    State save() const {
        return {m_pos, m_split, m_splitToken, m_prevEnd, m_scratch.size(), m_recovering, m_deferred.size()};
    }
    void restore(const State& state);
    /// Speculation: errors inside are counted, not reported; endSpeculation says whether there were none.
    uint32_t beginSpeculation() {
        ++m_speculating;
        return m_failures;
    }
    bool endSpeculation(uint32_t failuresBefore) {
        --m_speculating;
        return m_failures == failuresBefore;
    }
    /// After a failed speculation: whether it failed at the nesting limit (rather than on the tokens).
    bool takeDepthAbort() {
        bool aborted = m_depthAborted;
        if (m_speculating == 0) m_depthAborted = false;
        return aborted;
    }
    bool speculating() const { return m_speculating > 0; }
    /// Keeps what a successful speculation parsed: its deferred misuse diagnostics are reported once no
    /// speculation is left.
    void commitSpeculation();

    /// Reports (unless speculating, recovering from an earlier error, or at the same place as the last error);
    /// returns the diagnostic to add notes to, or null when it was not reported.
    Diagnostic* error(DiagCode code, SourceSpan span, std::string message);
    /// For misplaced but well-formed constructs (`else` without `if`, a too large literal ...): reported
    /// even while recovering, without entering recovery.
    Diagnostic* reportMisuse(DiagCode code, SourceSpan span, std::string message);
    /// "expected <what>, found <the current token>" at the current token.
    Diagnostic* errorExpected(DiagCode code, std::string_view what);
    std::string describe(const Token& token) const;
    bool recovering() const { return m_recovering; }
    void endRecovery() { m_recovering = false; }

    /// Skips to a likely start of the next statement / declaration; see Parser.cpp for the rules.
    void syncStatement();
    void syncDeclaration();
    void syncTo(bool declarations);
    /// After the nesting limit: skips what is left of the current nested construct (balanced), stopping before
    /// its closing token or a `;`.
    void skipNestedRemainder();

    struct DepthGuard {
        ParserImpl& parser;
        bool ok;
        explicit DepthGuard(ParserImpl& p) : parser(p), ok(++p.m_depth <= p.maxDepth) {}
        ~DepthGuard() { --parser.m_depth; }
    };
    /// Reports E0206 (once per nest) and skips the rest of the construct. Callers then return a placeholder.
    void nestingTooDeep();

    // ---- Nodes and lists (Parser.cpp) -------------------------------------------------------------
    template <typename T>
    T* make(SourceLoc begin) {
        T* node = m_context.make<T>();
        node->span.begin = begin;
        uint32_t column;
        m_locator.locate(begin, node->line, column);
        node->column = uint16_t(column < 65535 ? column : 65535);
        return node;
    }
    template <typename T>
    T* make(const Token& first) {
        return make<T>(first.loc);
    }
    /// Ends a node's span at the last consumed token.
    template <typename T>
    T* finish(T* node) {
        uint32_t begin = node->span.begin.raw;
        node->span.length = m_prevEnd > begin ? m_prevEnd - begin : 0;
        return node;
    }
    ErrorExpr* makeError() { return make<ErrorExpr>(peek()); }

    /// Child lists are built on one scratch stack (recursive descent nests them properly) and copied into
    /// the arena when complete.
    size_t mark() const { return m_scratch.size(); }
    void push(Node* node) { m_scratch.push_back(node); }
    template <typename T>
    ArenaSpan<T*> popList(size_t from) {
        size_t count = m_scratch.size() - from;
        ArenaSpan<T*> out;
        if (count) {
            T** data = static_cast<T**>(m_context.arena().allocate(sizeof(T*) * count, alignof(T*)));
            for (size_t i = 0; i < count; ++i) data[i] = static_cast<T*>(m_scratch[from + i]);
            out = ArenaSpan<T*>(data, uint32_t(count));
        }
        m_scratch.resize(from);
        return out;
    }
    template <typename T>
    ArenaSpan<T> copyList(const std::vector<T>& items) {
        return m_context.copy(items);
    }

    // ---- Declarations (ParserDecls.cpp, ParserDeclarators.cpp) -----------------------------------------
    /// What precedes a declaration: attributes and modifiers.
    struct Prefix {
        SourceLoc begin;
        ArenaSpan<Attribute*> attributes;
        ModifierSet modifiers;
        bool empty() const { return attributes.empty() && modifiers.empty(); }
    };
    /// The declaration being parsed inside: for constructors named after their struct, and for parents.
    struct Container {
        DeclContext context;
        Decl* decl = nullptr;
        std::string_view structName;
    };
    /// Parses one declaration at the current token and pushes what it declares (0, 1 or several decls for
    /// `float a, b;`) on the scratch stack.
    void parseDeclaration(const Container& container);
    void parseDeclarationAfterPrefix(const Container& container, Prefix& prefix);
    /// `__ignored_block`, `__transparent_block` or `__file_decl` followed by `{`: parses the block (members
    /// joining `container`) and returns true; otherwise consumes nothing and returns false.
    bool parseBlockDeclaration(const Container& container);
    /// At `*` after a type: true when a declarator follows (`T* p,` `T* p)` `T* p;` `T* p =` ...), so
    /// the `*` makes a pointer type rather than a multiplication.
    bool pointerDeclaratorFollows() const;
    /// Members up to the closing brace (consumed); `openBrace` was consumed already.
    ArenaSpan<Decl*> parseMembers(const Container& container, const Token& openBrace);
    Decl* parseStruct(const Container& container, Prefix& prefix);
    Decl* parseInterface(const Container& container, Prefix& prefix);
    Decl* parseExtension(const Container& container, Prefix& prefix);
    Decl* parseEnum(const Container& container, Prefix& prefix);
    Decl* parseCBuffer(const Container& container, Prefix& prefix);
    Decl* parseNamespace(const Container& container, Prefix& prefix);
    Decl* parseModuleReference(const Container& container, Prefix& prefix, Keyword keyword);
    /// The bases after `:` and the where clauses, then the body (or `;` for a forward declaration).
    void parseAggregateRest(AggregateDecl* decl, DeclContext bodyContext, std::string_view structName);

    Decl* parseTypedef(Prefix& prefix);
    Decl* parseTypeAlias(Prefix& prefix);
    Decl* parseAssociatedType(const Container& container, Prefix& prefix);
    Decl* parseConstructor(const Container& container, Prefix& prefix);
    Decl* parseProperty(Prefix& prefix);
    Decl* parseSubscript(Prefix& prefix);
    /// `{ get { ... } set(T v) { ... } }` (or `;` for none) of a property or subscript.
    ArenaSpan<AccessorDecl*> parseAccessors(Decl* owner);
    /// `type name ...`: a function (name followed by `(` or `<`) or variables; pushes the decls.
    void parseTypedDeclaration(const Container& container, Prefix& prefix, Expr* type);
    void parseFunctionRest(const Container& container, Prefix& prefix, Expr* type, Identifier name);
    void parseParams(CallableDecl* callable, bool modern = false);
    ParamDecl* parseParam();
    /// Slang's `func name<G>(x : T, y : inout T = 1) -> R where ... { ... }` (`func` already current).
    void parseFuncDeclaration(const Container& container, Prefix& prefix);
    /// A parameter in the `name : T` form of `func` declarations (modifiers before the name or the type).
    ParamDecl* parseModernParam();
    /// Declarators after `type`, the first name already read: pushes one VarDecl each; consumes the `;`.
    void parseVarDeclarators(const Container& container, Prefix& prefix, Expr* type, Identifier firstName);
    /// `let x : T = e;` and `var x = e;`.
    void parseLetOrVar(const Container& container, Prefix& prefix, VarSyntax syntax);
    Expr* parseArrayDeclarators(Expr* type);
    /// The body of a function (a block) or `;`.
    BlockStmt* parseFunctionBody();

    GenericParamList* takePendingGenerics();
    void setParents(ArenaSpan<Decl*> decls, Decl* parent);

    // ---- Types, generics, prefixes, semantics (ParserTypes.cpp) ------------------------------------
    Expr* parseType();
    /// `<args>` after a generic's name (the `<` is current).
    GenericAppExpr* parseGenericArgs(Expr* base);
    /// `<params>` of a generic declaration (the `<` is current).
    GenericParamList* parseGenericParams(bool prefixSyntax);
    Decl* parseGenericParam();
    /// `where` clauses, added to `generics` (made when null); returns it.
    GenericParamList* parseWhereClauses(GenericParamList* generics, SourceLoc begin);
    /// Attributes and modifiers in any order; `parameter` enables the parameter-only modifiers.
    Prefix parsePrefix(bool parameter);
    ArenaSpan<Attribute*> parseAttributes();
    /// `layout(binding = 0, row_major, ...)`: attributes pushed on the scratch stack, modifiers into `prefix`.
    void parseLayoutQualifiers(Prefix& prefix, std::vector<WrittenModifier>& written);
    /// One `[a, b(1)]` or `[[vk::binding(0)]]`, its attributes pushed on the scratch stack.
    void parseAttributeGroup();
    Attribute* parseAttribute();
    ArenaSpan<Semantic*> parseSemantics(bool allowBitField);
    /// Types separated by `&` (bounds) and / or `,` (conformance lists).
    ArenaSpan<Expr*> parseTypeList(bool allowAmpersand, bool allowComma);

    // ---- Statements (ParserStmts.cpp) ----------------------------------------------------------------
    Stmt* parseStatement();
    BlockStmt* parseBlock();
    Stmt* parseDeclOrExpressionStatement();
    Stmt* parseLocalDeclaration(Prefix& prefix, Expr* type, SourceLoc begin);
    Stmt* parseIf();
    /// `(let x = e)` of Slang's if-let.
    VarDecl* parseIfLetBinding();
    Stmt* parseFor();
    /// `( expression )` after if/while/switch; an ErrorExpr when the `(` is missing.
    Expr* parseParenthesizedCondition();
    Stmt* parseWhile();
    Stmt* parseDoWhile();
    Stmt* parseSwitch();
    /// True when the tokens at the current one read as the start of a local declaration.
    bool atLocalDeclarationStart();

    // ---- Expressions (ParserExprs.cpp) ---------------------------------------------------------------
    Expr* parseExpression();
    Expr* parseAssignment();
    Expr* parseConditional();
    Expr* parseBinary(int minPrecedence);
    Expr* parseUnary();
    Expr* parseParenOrCast();
    Expr* parsePostfix(Expr* base);
    Expr* parsePrimary();
    Expr* parseInitList();
    Expr* parseIntLiteral();
    Expr* parseFloatLiteral();
    /// `base<args>` if the tokens read as a generic application in an expression (speculative, memoised).
    Expr* tryGenericApp(Expr* base);
    bool isCast(const Expr* inner) const;
    /// Call arguments / generic arguments: the generic depth is reset inside brackets.
    uint32_t m_genericDepth = 0;

private:
    const Token* m_tokens = nullptr;
    uint32_t m_count = 0;
    std::vector<Token> m_ownTokens;  // a copy without Invalid tokens, when there were any
    const SourceManager& m_sources;
    DiagnosticSink& m_diagnostics;
    AstContext& m_context;
    LineLocator m_locator;

    uint32_t m_pos = 0;
    bool m_split = false;  // the current token is what remains of a split `>>` (m_splitToken)
    Token m_splitToken;
    uint32_t m_prevEnd = 0;  // global offset just after the last consumed token
    std::vector<Node*> m_scratch;

    uint32_t m_depth = 0;
    uint32_t m_speculating = 0;
    uint32_t m_failures = 0;  // every error, reported or not
    bool m_recovering = false;
    SourceLoc m_lastErrorLoc;
    /// Per token position: whether `<` there opened no generic application (kNotGeneric) or was abandoned at
    /// the nesting limit (kTooDeep, then parsed as generic arguments for real).
    enum : uint8_t { kUnknown, kNotGeneric, kTooDeep };
    std::vector<uint8_t> m_genericAt;
    bool m_depthAborted = false;         // a speculation hit the nesting limit (sticky until no speculation is left)
    bool m_depthReported = false;        // E0206 was reported for the current top-level declaration
    std::vector<Diagnostic> m_deferred;  // misuse diagnostics found while speculating

public:
    GenericParamList* m_pendingGenerics = nullptr;  // from `__generic<...>` before the declaration
    bool m_sawModuleDeclaration = false;            // a declaration other than `module` was parsed at module scope
    SourceSpan m_firstDeclaration;                  // of the module's first declaration other than `module`
};

/// A builtin scalar, vector or matrix type name (`float`, `uint3`, `half4x4`, `vector`, `matrix` ...).
bool isBuiltinTypeName(std::string_view word);

}  // namespace facet::compiler::detail
