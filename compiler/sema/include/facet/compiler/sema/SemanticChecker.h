#pragma once
// The semantic checker: resolves every name and type of a module, fills the AST's `Expr::type` and
// `Decl::checked` slots, and checks what the language requires (conversions, overloads, conformances,
// generics against their bounds). After checkModule, every expression has a type (the error type where
// something was diagnosed) and every declaration a DeclInfo.
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ast/AstContext.h"
#include "facet/compiler/sema/Type.h"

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
    /// A compile-time integer value (enum cases, `static const int`, generic value parameters: Param).
    IntVal value;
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

    /// The declaration a name, member or call expression was resolved to (null when none, or a builtin).
    ast::Decl* resolvedDecl(const ast::Expr* expr) const;
    /// The generic arguments a call of a generic function was resolved with (explicit or inferred), in the
    /// order of the callee's generic parameters; empty for other calls.
    const std::vector<ast::GenericArg>& genericArguments(const ast::CallExpr* call) const;
    /// The intrinsic a call resolved to (`dot`, `mul` ...), or null when it called something else.
    const sema::Intrinsic* resolvedIntrinsic(const ast::CallExpr* call) const;
    ast::TypeContext& types();

private:
    std::unique_ptr<sema::Checker> m_impl;
};

}  // namespace facet::compiler
