#pragma once
// The HLSL system-value semantics as GLSL builtins, per stage and direction (LegalizeEntryPoint uses it).
#include <string>

#include "facet/compiler/ir/Ir.h"

namespace facet::compiler::passes {

/// What one SV_ semantic is on a GLSL target.
struct SystemValue {
    const char* name = nullptr;     // the GLSL builtin (gl_FragCoord)
    ast::ScalarKind scalar = ast::ScalarKind::Int;
    uint32_t size = 1;              // vector size of the builtin (or of one element, for arrays)
    bool firstElement = false;      // gl_SampleMask / gl_SampleMaskIn: the value is element 0 of the array
    bool distances = false;         // gl_ClipDistance / gl_CullDistance: one array element per component
    const char* minus = nullptr;    // Slang's relative ids: the value is name - minus (gl_BaseInstance)
    const char* extension = nullptr;       // a GLSL extension the builtin needs
    const char* redeclaration = nullptr;   // a redeclaration the stage must carry (depth layout qualifiers)
};

/// The builtin for `semantic` (upper case, without its index) as a `stage` input or output on the Vulkan or
/// GL flavour of GLSL; null when there is none, with `why` set when the semantic exists but this target or
/// stage lacks it.
const SystemValue* findSystemValue(const std::string& semantic, ir::Stage stage, bool input, bool vulkan,
                                   std::string& why);

}  // namespace facet::compiler::passes
