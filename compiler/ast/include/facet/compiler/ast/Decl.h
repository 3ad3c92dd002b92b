#pragma once
// Declaration nodes and the helpers they own (attributes, semantics, generic parameter lists). Generic
// parameters are kept on the declaration they parameterise, whichever syntax introduced them
// (`struct S<T : I>` or `__generic<T : I> struct S`); `where` clauses join the same list as constraints.
#include "facet/compiler/ast/Expr.h"
#include "facet/compiler/ast/Modifiers.h"
#include "facet/compiler/ast/Stmt.h"

namespace facet::compiler::ast {

/// `[name(args)]` or `[[scope::name(args)]]` before a declaration or statement.
class Attribute : public Node {
public:
    FACET_AST_CONCRETE(Attribute)
    Identifier scope;  // `vk` in `[[vk::binding(0)]]`; empty when unscoped
    Identifier name;
    ArenaSpan<Expr*> args;
};

enum class SemanticKind : uint8_t {
    Semantic,    // `: SV_Position`, `: TEXCOORD0`
    Register,    // `: register(b0)`, `: register(t1, space2)`, `: register(ps_5_0, s0)`
    PackOffset,  // `: packoffset(c0.y)`
    BitField,    // `: 4` after a field (bit width)
};

/// What follows a declarator after `:`. Field use depends on semanticKind.
class Semantic : public Node {
public:
    FACET_AST_CONCRETE(Semantic)
    SemanticKind semanticKind = SemanticKind::Semantic;
    Identifier name;       // the semantic, or the register / packoffset slot (`b0`, `c0`)
    Identifier space;      // register: `space2`
    Identifier profile;    // register: `ps_5_0` in the three-part form
    Identifier component;  // packoffset: `y` in `c0.y`
    Expr* bitWidth = nullptr;
};

class GenericConstraintDecl;

/// The generic parameters of a declaration and its `where` constraints. A declaration with only `where`
/// clauses (constraining an enclosing generic's parameters) has one with no params.
class GenericParamList : public Node {
public:
    FACET_AST_CONCRETE(GenericParamList)
    ArenaSpan<class Decl*> params;  // GenericTypeParamDecl and GenericValueParamDecl, in order
    ArenaSpan<GenericConstraintDecl*> constraints;
    bool prefixSyntax = false;  // written `__generic<...>` before the declaration
};

class Decl : public Node {
public:
    FACET_AST_FAMILY(ModuleDecl, UsingDecl)
    Identifier name;  // empty for declarations without one (extensions, imports ...)
    ModifierSet modifiers;
    ArenaSpan<Attribute*> attributes;
    Decl* parent = nullptr;  // the enclosing declaration (null for the module and for locals)
    /// Filled by the checker.
    DeclInfo* checked = nullptr;
};

class ContainerDecl : public Decl {
public:
    FACET_AST_FAMILY(ModuleDecl, EnumDecl)
    ArenaSpan<Decl*> members;
};

/// A parsed source module: its declarations in order (including its `module`, `import` ... declarations).
class ModuleDecl : public ContainerDecl {
public:
    FACET_AST_CONCRETE(ModuleDecl)
};

/// `namespace a { ... }`; `namespace a.b { }` and `namespace a::b { }` become nested NamespaceDecls.
class NamespaceDecl : public ContainerDecl {
public:
    FACET_AST_CONCRETE(NamespaceDecl)
};

/// `cbuffer Name : register(b0) { fields }` (and `tbuffer`).
class CBufferDecl : public ContainerDecl {
public:
    FACET_AST_CONCRETE(CBufferDecl)
    bool isTBuffer = false;
    ArenaSpan<Semantic*> semantics;
};

/// Declarations with generic parameters, conformances and members.
class AggregateDecl : public ContainerDecl {
public:
    FACET_AST_FAMILY(StructDecl, EnumDecl)
    GenericParamList* generics = nullptr;
    ArenaSpan<Expr*> bases;  // `: IFoo, IBar` (for an enum: its underlying type)
    bool hasBody = true;     // false for a forward declaration `struct S;`
};

class StructDecl : public AggregateDecl {
public:
    FACET_AST_CONCRETE(StructDecl)
    bool isClass = false;  // written `class`
};

class InterfaceDecl : public AggregateDecl {
public:
    FACET_AST_CONCRETE(InterfaceDecl)
};

/// `extension Target : IFoo { ... }`; Target may be an interface (`extension IBxDF : IAcceptQuadLight {}`).
class ExtensionDecl : public AggregateDecl {
public:
    FACET_AST_CONCRETE(ExtensionDecl)
    Expr* targetType = nullptr;
};

/// `enum E { A, B = 3 }`, `enum class E : uint { ... }`; members are EnumCaseDecls.
class EnumDecl : public AggregateDecl {
public:
    FACET_AST_CONCRETE(EnumDecl)
    bool isClass = false;
    Type* underlying = nullptr;  // the checked tag type (`enum E : uint`); null for the default, int
};

class ParamDecl;
class BlockStmt;

class CallableDecl : public Decl {
public:
    FACET_AST_FAMILY(FuncDecl, AccessorDecl)
    GenericParamList* generics = nullptr;
    ArenaSpan<ParamDecl*> params;
    ArenaSpan<Semantic*> semantics;  // on the result: `float4 main() : SV_Target`
    BlockStmt* body = nullptr;       // null for a declaration without a body (interface requirement)
};

class FuncDecl : public CallableDecl {
public:
    FACET_AST_CONCRETE(FuncDecl)
    Expr* returnType = nullptr;
    bool isOperator = false;  // `T operator+(T a, T b)`: name holds the operator ("+", "()", "[]")
};

/// `__init(params) { ... }`, or a member function named after its struct (`S(int a) { ... }`).
class ConstructorDecl : public CallableDecl {
public:
    FACET_AST_CONCRETE(ConstructorDecl)
};

enum class AccessorKind : uint8_t { Get, Set, Ref };

/// `get { ... }`, `set(T value) { ... }`, `ref { ... }`, or `get;` in a requirement (body null).
class AccessorDecl : public CallableDecl {
public:
    FACET_AST_CONCRETE(AccessorDecl)
    AccessorKind accessorKind = AccessorKind::Get;
};

/// `__subscript(int i, int j) -> T { get { ... } set { ... } }`: params are the indices.
class SubscriptDecl : public CallableDecl {
public:
    FACET_AST_CONCRETE(SubscriptDecl)
    Expr* returnType = nullptr;
    ArenaSpan<AccessorDecl*> accessors;  // empty for `__subscript(...) -> T;` (an implied getter)
};

class VarDeclBase : public Decl {
public:
    FACET_AST_FAMILY(VarDecl, ParamDecl)
    Expr* typeExpr = nullptr;  // with array declarators folded in; null for `let x = e` / `var x = e`
    Expr* init = nullptr;      // initialiser, or a parameter's default argument
    ArenaSpan<Semantic*> semantics;
};

enum class VarSyntax : uint8_t { Typed, Let, Var };

/// A global, field, cbuffer member or local variable (`static const float PI = 3.14;`).
class VarDecl : public VarDeclBase {
public:
    FACET_AST_CONCRETE(VarDecl)
    VarSyntax syntax = VarSyntax::Typed;
};

/// A function or constructor parameter (its name may be empty in a declaration without a body).
class ParamDecl : public VarDeclBase {
public:
    FACET_AST_CONCRETE(ParamDecl)
};

class EnumCaseDecl : public Decl {
public:
    FACET_AST_CONCRETE(EnumCaseDecl)
    Expr* value = nullptr;  // null when implicit
};

/// `property uint bits { get { ... } set { ... } }`, `property bits : uint { get; set; }`.
class PropertyDecl : public Decl {
public:
    FACET_AST_CONCRETE(PropertyDecl)
    Expr* typeExpr = nullptr;
    ArenaSpan<AccessorDecl*> accessors;
};

/// `typedef T Name;` or `typealias Name<params> = T;`.
class TypeAliasDecl : public Decl {
public:
    FACET_AST_CONCRETE(TypeAliasDecl)
    GenericParamList* generics = nullptr;
    Expr* aliased = nullptr;
    bool typedefSyntax = false;
};

/// `associatedtype Name : IBound;` in an interface.
class AssociatedTypeDecl : public Decl {
public:
    FACET_AST_CONCRETE(AssociatedTypeDecl)
    ArenaSpan<Expr*> bounds;
    GenericParamList* whereClauses = nullptr;  // constraints only
};

/// `T`, `T : IFoo`, `T : IFoo & IBar`, `T = Default` in a generic parameter list.
class GenericTypeParamDecl : public Decl {
public:
    FACET_AST_CONCRETE(GenericTypeParamDecl)
    ArenaSpan<Expr*> bounds;
    Expr* defaultType = nullptr;
};

/// `let N : int`, `let N : int = 4`, or the C-style form `int N`.
class GenericValueParamDecl : public Decl {
public:
    FACET_AST_CONCRETE(GenericValueParamDecl)
    Expr* typeExpr = nullptr;  // null for `let N` without a type
    Expr* defaultValue = nullptr;
};

/// `subject : bound` from a `where` clause (one per bound).
class GenericConstraintDecl : public Decl {
public:
    FACET_AST_CONCRETE(GenericConstraintDecl)
    Expr* subject = nullptr;
    Expr* bound = nullptr;
};

/// The module-level declarations that name a module or file: a dotted path (`a.b`) or a string (`"file"`).
class ModuleReferenceDecl : public Decl {
public:
    FACET_AST_FAMILY(ImportDecl, UsingDecl)
    ArenaSpan<Identifier> path;
    std::string_view fileName;  // the string's contents, without quotes; empty for the path form
};

/// `import a.b;`, `import "file";`, `__import a;` (legacy), `__exported import a;` (modifier Exported).
class ImportDecl : public ModuleReferenceDecl {
public:
    FACET_AST_CONCRETE(ImportDecl)
    bool legacySyntax = false;  // written `__import`
};

/// `module name;`, the first declaration of a module.
class ModuleNameDecl : public ModuleReferenceDecl {
public:
    FACET_AST_CONCRETE(ModuleNameDecl)
};

/// `implementing name;` in a file that is part of a module.
class ImplementingDecl : public ModuleReferenceDecl {
public:
    FACET_AST_CONCRETE(ImplementingDecl)
};

/// `__include "file";` (or `__include name;`): another file of this module.
class IncludeDecl : public ModuleReferenceDecl {
public:
    FACET_AST_CONCRETE(IncludeDecl)
};

/// `using ns.sub;` or `using namespace ns;`.
class UsingDecl : public ModuleReferenceDecl {
public:
    FACET_AST_CONCRETE(UsingDecl)
};

}  // namespace facet::compiler::ast
