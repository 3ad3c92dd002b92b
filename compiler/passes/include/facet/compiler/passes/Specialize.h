#pragma once
// Specialization: an entry point of a (generic) IR module plus concrete generic arguments -> a new module
// holding only what that kernel needs, with nothing generic left:
//   - every reachable function is cloned once per distinct argument list (a cache keyed by the function and
//     its arguments), types substituted and associated types replaced by their witnesses (M.Pattern ->
//     Lambertian);
//   - WitnessCall nodes become direct calls of the conforming type's method, found in the witness tables;
//   - generic value parameters are folded to constants (`let N : int` in loop bounds and array sizes);
//   - each concrete struct type used gets an instance (`LightArray<PointLight,4>`), ordered so that a
//     struct follows the structs of its fields.
// The output passes validateModule with requireSpecialized; anything still generic is an internal error.
#include <memory>
#include <vector>

#include "facet/common/Result.h"
#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler {

/// How deep specializations may nest (a generic calling itself with ever larger arguments stops here).
constexpr uint32_t kMaxSpecializationDepth = 64;

/// Specializes `entry` of `module` with `args` (one per generic parameter of the entry, in order), and the
/// program's global specialization parameters (`type_param`s, interface-typed globals) as `globals` maps them.
/// Problems (wrong argument count, an argument that does not satisfy a bound, a missing witness, generic
/// recursion) are reported to `diagnostics` at the entry point and give an error result.
Result<std::unique_ptr<ir::Module>> specializeEntryPoint(const ir::Module& module, const ir::Function& entry,
                                                         const std::vector<ast::GenericArg>& args,
                                                         SemanticChecker& checker, DiagnosticSink& diagnostics,
                                                         const ast::Substitution& globals = {});

/// True when concrete `type` conforms to `iface` as specialization finds it (a witness table of the module,
/// or a builtin conformance): the check of a program's specialization arguments.
bool conformsForSpecialization(const ir::Module& module, SemanticChecker& checker, ast::Type* type,
                               const ast::InterfaceDecl* iface);

}  // namespace facet::compiler
