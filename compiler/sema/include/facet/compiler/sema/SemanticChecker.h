#pragma once
// The semantic checker: resolves every name and type of a module, fills the AST's `Expr::type` and
// `Decl::checked` slots, and checks what the language requires (conversions, overloads, conformances,
// generics against their bounds). After checkModule, every expression has a type (the error type where
// something was diagnosed) and every declaration a DeclInfo.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ast/AstContext.h"
#include "facet/compiler/sema/Type.h"

namespace facet::compiler::sema {
struct Scope;
enum class CoreMethod : uint8_t;
}

namespace facet::compiler::ast {

/// What the checker knows about a declaration.
class DeclInfo {
public:
    enum class State : uint8_t { Unresolved, Resolving, Resolved };
    State state = State::Unresolved;
    bool bodyChecked = false;
    /// Variables and parameters: their type. Type declarations (struct, interface, enum, typedef, associated
    /// type, generic parameter): the type they declare. Functions: the result type.
    Type* type = nullptr;
    std::vector<Type*> paramTypes;  // functions and constructors
    /// Interfaces: the interfaces they inherit (extensions of them included). Structs and extensions: the
    /// interfaces they declare conformance to. Generic parameters and associated types: their bounds.
    std::vector<Type*> bases;
    /// A `where A == B` constraint: B (the constraint's subject, A, is `type`).
    Type* equalType = nullptr;
    /// A compile-time integer value (enum cases, `static const int`, generic value parameters: Param).
    IntVal value;
    /// Where the declaration's header is resolved (the checker's scope; null: the current one). Kept here
    /// rather than in a map: it is looked up for every declaration the checker resolves.
    sema::Scope* headerScope = nullptr;
    /// The scope of a container's, generic function's or generic alias's body (null when it has none).
    sema::Scope* bodyScope = nullptr;
};

}  // namespace facet::compiler::ast

namespace facet::compiler {

namespace sema {
class Checker;
struct Intrinsic;
}

/// Finds and parses the module an `import` names (`a.b` as "a.b", or the string of `import "file"`); returns
/// null when there is none. The driver supplies one that searches its module path; a loader may return the
/// same ModuleDecl for the same name, and the checker checks each module once.
using ModuleLoader = std::function<ast::ModuleDecl*(std::string_view name)>;
/// Finds and parses a file of the current module that `__include "path";` names (`__include a.b;` asks for
/// "a/b.slang"); `from` is the include's location, for a path relative to the including file. Returns null
/// when there is none. A loader may return the same ModuleDecl for the same file; each is collected once.
using IncludeLoader = std::function<ast::ModuleDecl*(std::string_view path, SourceLoc from)>;

/// What an `import` asks for, as a ModuleLocator sees it.
struct ModuleRequest {
    std::string_view name;    // `a.b` as "a.b"; the string of `import "dir/file.slang";`
    bool isFileName = false;  // the string form (a path, perhaps without its .slang)
    SourceLoc from;           // the import: the importing file's folder is searched first
};
/// What a ModuleLocator found: the module, or null and, for the error, what it tried ("looked for x.slang,
/// y.slang in: dirA, dirB").
struct ModuleLookup {
    ast::ModuleDecl* module = nullptr;
    std::string searched;
};
/// The full form of ModuleLoader (the driver's and the Session's): one lookup per request; the same file
/// reached by two spellings must be the same ModuleDecl (the checker checks it once).
using ModuleLocator = std::function<ModuleLookup(const ModuleRequest& request)>;

/// `a.b` as "a.b", or the string of the `"file"` form.
std::string moduleReferenceName(const ast::ModuleReferenceDecl& ref);
/// The files an `__include` may name, in the order tried: `__include a.b_c;` is a/b-c.slang (Slang maps an
/// identifier's underscores to hyphens), then a/b_c.slang; `__include "part";` is part.slang, then part.
std::vector<std::string> includePathCandidates(const ast::IncludeDecl& include);

/// One data member of a concrete struct type, as the layout stage needs it: its type with the struct's generic
/// arguments substituted and associated types normalised. The declaration belongs to the AST.
struct FieldInfo {
    std::string_view name;
    ast::VarDecl* decl = nullptr;
    ast::Type* type = nullptr;
    ast::ModifierSet modifiers;  // row_major / column_major among them
};

class SemanticChecker {
public:
    SemanticChecker(ast::AstContext& context, const SourceManager& sources, DiagnosticSink& diagnostics);
    ~SemanticChecker();
    SemanticChecker(const SemanticChecker&) = delete;
    SemanticChecker& operator=(const SemanticChecker&) = delete;

    /// Resolves names and types in the module, fills the AST's type slots, checks everything it can; errors
    /// are diagnosed and recovered from (an error type that suppresses follow-on errors).
    void checkModule(ast::ModuleDecl& module);
    /// How `import` finds modules; without one, every import is diagnosed as not found.
    void setModuleLoader(ModuleLoader loader);
    /// The same with the request's form and place and a description of what was searched (used over the
    /// plain loader when both are set).
    void setModuleLocator(ModuleLocator locator);
    /// Code in `module` may name every declaration of what it imports, whatever its access (the Session's type
    /// queries, which resolve names as inside the module they query). Call before checking it.
    void ignoreAccessIn(const ast::ModuleDecl& module);
    /// How `__include` finds the other files of a module; without one, every include is diagnosed.
    void setIncludeLoader(IncludeLoader loader);

    /// The declaration a name, member or call expression was resolved to (null when none, or a builtin).
    ast::Decl* resolvedDecl(const ast::Expr* expr) const;
    /// The generic arguments a call of a generic function was resolved with (explicit or inferred), in the
    /// order of the callee's generic parameters; empty for other calls.
    const std::vector<ast::GenericArg>& genericArguments(const ast::CallExpr* call) const;
    /// The intrinsic a call resolved to (`dot`, `mul` ...), or null when it called something else.
    const sema::Intrinsic* resolvedIntrinsic(const ast::CallExpr* call) const;
    /// The call of an operator function a binary, unary or compound-assignment expression resolved to (its
    /// operands are the call's arguments, or its callee's base and arguments for an instance operator); null
    /// for builtin operators. A compound assignment's call is to `operator+=` itself or to `operator+`.
    const ast::CallExpr* operatorCall(const ast::Expr* expr) const;
    /// The core interface requirement a method call resolved to (`a.add(b)` on an int, `t.toInt()` on a
    /// `T : IInteger`: sema/CoreMethods.h); CoreMethod::None for other calls.
    sema::CoreMethod coreMethod(const ast::CallExpr* call) const;
    /// True when type parameter `type` conforms to IDefaultInitializable (through its bounds).
    bool isDefaultInitializable(ast::Type* type);
    /// `reinterpret<T>(v)`: the expression it expands to (an initializer list of T's leaves, or one leaf for
    /// a scalar T), to be lowered as an initializer of T; null for other calls.
    ast::Expr* reinterpretExpansion(const ast::CallExpr* call) const;
    ast::TypeContext& types();

    // Queries for the passes after checking (lowering to IR, specialization); see WitnessQuery.cpp.
    /// The member of `conformer` (a concrete or generic struct type) that satisfies `requirement` of
    /// interface `iface` (an Interface type, with its generic arguments); null when none does.
    ast::Decl* witnessFor(ast::Type* conformer, ast::Type* iface, ast::Decl* requirement);
    /// The type an associated type or alias stands for once its base is known (`M.Pattern` with M =
    /// TexturedLambertian is Lambertian); other types unchanged.
    ast::Type* normalize(ast::Type* type);
    /// `type` with generic parameters replaced, then normalized.
    ast::Type* substitute(ast::Type* type, const ast::Substitution& subst);
    /// True when builtin scalar or vector `type` conforms to `iface`, one of the core module's interfaces
    /// (`int : IArithmetic`); generic code on it is specialized by substitution, without a witness table.
    bool isBuiltinConformance(ast::Type* type, const ast::InterfaceDecl* iface);
    /// The interfaces `iface` inherits, itself first (extensions of interfaces included).
    std::vector<ast::InterfaceDecl*> interfaceClosure(ast::InterfaceDecl* iface);
    /// The non-static fields of a struct type in declaration order, after its base part (a field `_base` of
    /// the base struct's type, null decl) when it inherits from a struct; empty for a
    /// type that is not a struct. The types are as concrete as `concreteStruct`'s arguments make them.
    std::vector<FieldInfo> fieldsOf(ast::Type* concreteStruct);
    /// The arguments of `iface` (a generic interface in the closure of the applied interface `appliedBase`),
    /// as `appliedBase` gives them: IConvert<float> for iface IConvert; empty for a non-generic interface.
    std::vector<ast::GenericArg> interfaceArgs(ast::Type* appliedBase, const ast::InterfaceDecl* iface);
    /// The arguments `subject` (a generic parameter through its bounds, or a struct through its
    /// conformances) gives generic interface `iface`; empty when none or not generic.
    std::vector<ast::GenericArg> interfaceArgsOf(ast::Type* subject, const ast::InterfaceDecl* iface);
    /// The `__init()` requirement of `type`'s bounds (a generic parameter, associated type or This), or null.
    ast::ConstructorDecl* defaultConstructorRequirement(ast::Type* type);
    /// True when extension `ext` applies to `subject` (its target pattern matches and its bounds hold);
    /// `args` gets the arguments of the extension's generic parameters, in order.
    bool matchExtension(const ast::ExtensionDecl* ext, ast::Type* subject, std::vector<ast::GenericArg>& args);

private:
    std::unique_ptr<sema::Checker> m_impl;
};

}  // namespace facet::compiler
