#pragma once
// Helpers of the shader library tests: a session that finds the library, and compiling one pipeline of a
// design for a target with every check the target allows (spirv-val for SPIR-V, a glslang link for GL).
#include <string>
#include <vector>

#include "facet/compiler/Session.h"
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::shaderlib::testing {

namespace fc = facet::compiler;

/// A session whose search paths are the library's.
fc::SessionDesc librarySessionDesc();

/// Compiles `vertex` + `fragment` of `module` with the type arguments (type expressions resolved in the module)
/// for `target`, and validates the result: spirv-val on each SPIR-V kernel, a glslang compile and link of the
/// GL stages. The error names the variant.
Result<const fc::CompiledProgram*> compileAndCheck(fc::Session& session, const fc::Module& module,
                                                   const std::string& vertex, const std::string& fragment,
                                                   const std::vector<std::string>& typeArgs, fc::Target target);

/// Compiles the blocks design (forwardVertex + forwardFragment of `forward`) for `target` with the material and
/// light environment types resolved in `scope` (a module that imports forward and whatever else names them,
/// such as quad_light). The error names the variant.
Result<const fc::CompiledProgram*> compileForwardVariant(fc::Session& session, const fc::Module& forward,
                                                         const fc::Module& scope, const std::string& material,
                                                         const std::string& lights, fc::Target target);

/// The kernel of a stage in a compiled program, or null.
const fc::Kernel* kernelOf(const fc::CompiledProgram& program, fc::Stage stage);

/// The lines of `code` that call texture( or texture sampling builtins and mention `name`.
std::vector<std::string> textureCallsMentioning(const std::string& code, const std::string& name);

}  // namespace facet::shaderlib::testing
