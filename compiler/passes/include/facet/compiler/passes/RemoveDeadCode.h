#pragma once
// Dead-code removal for a kernel. After it, the module holds only what `root` (the entry point, or the
// `main` wrapper LegalizeEntryPoint made) reaches: its functions, callees before callers (GLSL needs a
// function declared before its first call), the globals they name (a cbuffer with all its members, since its
// layout is theirs), and the structs the remaining types use, each after the structs of its fields.
#include "facet/compiler/ir/Ir.h"

namespace facet::compiler::passes {

void removeDeadCode(ir::Module& module, const ir::Function& root);

}  // namespace facet::compiler::passes
