#pragma once
// Reflection as JSON (docs/reflection-json.md): a compiled program's entry points (stage, thread-group size),
// its blocks with their Vulkan set and GL base slots, uniform data size and every field's offset, size and
// strides, every resource slot's binding on both APIs, GL's combined samplers, and the struct types used
// with their std140 layout. Keys in a fixed order and two-space indentation, so golden files diff cleanly.
#include <string>

#include "facet/compiler/Session.h"

namespace facet::compiler {

/// The JSON text for `program` (one object, ending with a newline). `source` names the module file.
std::string reflectionJson(const CompiledProgram& program, const std::string& source);

}  // namespace facet::compiler
