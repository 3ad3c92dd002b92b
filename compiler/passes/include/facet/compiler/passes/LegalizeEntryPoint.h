#pragma once
// LegalizeEntryPoint: GLSL entry points take no parameters and return nothing; stage inputs and outputs are
// global `in`/`out` variables and builtins. After this pass (run after LegalizeResources, so the entry point
// only has varying parameters left):
//   - every system-value semantic of the entry point's parameters, result and their struct fields is a
//     builtin global (SV_Position -> gl_Position in a vertex shader's outputs, gl_FragCoord in a fragment
//     shader's inputs, SV_DispatchThreadID -> gl_GlobalInvocationID, ...), listed in the interface;
//   - every other varying is a global with a location: inputs and outputs are numbered separately, each in
//     declaration order (parameters, then their fields depth first), so a vertex shader's outputs and the
//     fragment shader reading the same struct get the same numbers; SV_Target<n> is location n;
//   - a new function `main` (void, no parameters) reads the inputs into locals, calls the entry point and
//     writes its outputs; it carries the entry's stage and [numthreads].
// Constructs without a GLSL equivalent (bool varyings, unknown SV_ semantics) are reported E0002.
#include <string>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/passes/IrUtil.h"

namespace facet::compiler::passes {

/// One global of the stage interface.
struct InterfaceVariable {
    ir::Global* global = nullptr;
    bool isInput = true;
    bool isBuiltin = false;  // global->name is the GLSL builtin's name (gl_Position), declared by GLSL itself
    uint32_t location = 0;   // user varyings
    int32_t blendIndex = -1; // a fragment output's `[[vk::index(n)]]` (dual-source blending), -1 when none
    ir::Interpolation interpolation = ir::Interpolation::Default;
    std::string extension;      // builtins: the GLSL extension that declares it (GL_EXT_multiview), or empty
    std::string redeclaration;  // builtins: a declaration the stage must carry (a size, a depth layout), or empty
};

struct EntryInterface {
    ir::Function* main = nullptr;
    std::vector<InterfaceVariable> variables;
    const InterfaceVariable* find(const ir::Global* g) const;
};

struct EntryPointOptions {
    std::optional<ir::Stage> stage;  // empty: the entry point's own attribute
    bool vulkan = true;                 // gl_VertexIndex / gl_InstanceIndex (Vulkan) or gl_VertexID / gl_InstanceID
};

/// Builds the interface and `main` for `entry`; false when it reported an error.
bool legalizeEntryPoint(ir::Module& module, ir::Function& entry, TypeSource& types, const EntryPointOptions& options,
                        EntryInterface& out, DiagnosticSink& diagnostics);

}  // namespace facet::compiler::passes
