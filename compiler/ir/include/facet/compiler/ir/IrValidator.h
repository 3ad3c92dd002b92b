#pragma once
// Checks the invariants every pass relies on; run between passes in tests and debug builds. A failure is a
// compiler bug, never a user error: the messages name the function and the offending node for whoever
// fixes the pass.
#include <string>
#include <vector>

#include "facet/compiler/ir/Ir.h"

namespace facet::compiler::ir {

struct ValidateOptions {
    /// After specialization: no generic parameters, symbolic types, witness calls or generic values remain.
    bool requireSpecialized = false;
};

/// Every problem found (empty when the module is valid).
std::vector<std::string> validateModule(const Module& module, const ValidateOptions& options = {});

}  // namespace facet::compiler::ir
