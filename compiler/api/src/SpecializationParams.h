#pragma once
// The specialization parameters of a program (Slang's order): the global ones of the program's files in
// declaration order (`type_param T : I;` and interface-typed globals, ParameterBlock<I> ones included), then
// each entry point's generic parameters (its declared ones, then its interface-typed `uniform` parameters).
#include <string>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Session.h"
#include "facet/compiler/ast/Decl.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler::api {

struct SpecializationParam {
    const ast::GenericTypeParamDecl* param = nullptr;  // what an argument replaces
    const ast::Decl* declaredBy = nullptr;  // the type_param itself, or the interface-typed global / parameter
    std::vector<const ast::InterfaceDecl*> bounds;
    bool existential = false;  // an interface-typed parameter (not a type_param)
    std::string name() const { return std::string(declaredBy->name.text()); }
    /// "interface 'IMaterial'" / "type_param 'T : ILight'": how diagnostics and reflection describe it.
    std::string description() const;
};

/// The global specialization parameters declared by `files` (a program's files, in load order).
std::vector<SpecializationParam> globalSpecializationParams(const std::vector<ast::ModuleDecl*>& files);
/// True when generic parameter `param` of an entry point stands for an interface-typed uniform parameter.
bool isExistentialEntryParam(const ast::Decl* param);

/// What reflection reports of the program's interface-typed parameters and type_params, with `args` (the
/// request's, empty when unspecialized) in Slang's order.
std::vector<SpecializationParamInfo> describeSpecializationParams(const std::vector<SpecializationParam>& globals,
                                                                  const std::vector<EntryPointRef>& entries,
                                                                  const std::vector<SpecializationArg>& args,
                                                                  bool withEntryGenerics = false);
/// True when `param` (a layout parameter of a program laid out unspecialized) is an interface-typed one,
/// directly or as the element of its block: it has no layout until specialized.
bool isUnspecializedExistential(const ast::Type* type);

/// E0002 at each shader parameter of the program (a global, a cbuffer member, an entry point's uniform
/// parameter) that holds an interface other than as its own type or its block's element (an array of them, a
/// struct field, a buffer's element): those are not specialization parameters yet. True when any was reported.
bool reportInterfacesInsideParameters(DiagnosticSink& diagnostics, SemanticChecker& checker,
                                      const std::vector<ast::ModuleDecl*>& files,
                                      const std::vector<EntryPointRef>& entries);

/// A request without arguments for a program that has specialization parameters: E0421 at each global one
/// and each interface-typed entry parameter, naming it; true when any was reported (a program whose only
/// parameters are entry generics gets the argument-count error instead).
bool reportUnspecialized(DiagnosticSink& diagnostics, const std::vector<SpecializationParam>& globals,
                         const std::vector<EntryPointRef>& entries);
/// Checks the arguments of the global parameters (a concrete type conforming to each bound: E0423, E0422 at
/// the parameter) and maps each parameter to its argument in `out`.
bool bindGlobalArguments(DiagnosticSink& diagnostics, const ir::Module& module, SemanticChecker& checker,
                         const std::vector<SpecializationParam>& globals, const std::vector<ast::GenericArg>& args,
                         ast::Substitution& out);
/// The same checks for the interface-typed uniform parameters among `entry`'s generic parameters.
bool checkExistentialEntryArguments(DiagnosticSink& diagnostics, const ir::Module& module, SemanticChecker& checker,
                                    const ast::FuncDecl& entry, const std::vector<ast::GenericArg>& args);

}  // namespace facet::compiler::api
