#pragma once
// Reflection as JSON (docs/reflection-json.md). One document carries two shapes of the same bindings, whose
// top-level keys do not collide, so both are always written:
//   - Facet's shape: the program's blocks with their Vulkan set and GL base slots, uniform data size and every
//     field's offset, size and strides, every resource slot's binding on both APIs, GL's combined samplers, and
//     the struct types used with their std140 layout;
//   - slangc's shape (what `slangc -reflection-json` writes, for tools made for it): "parameters" with
//     `binding: {kind, index, ...}` and type layouts, and in each of "entryPoints" (shared by both shapes) its
//     uniform "parameters"; Facet's GL bindings are the extra key "facet:gl".
// "format" and "version" name the schema. Keys in a fixed order and two-space indentation, so golden files
// diff cleanly.
#include <string>

#include "facet/compiler/Session.h"

namespace facet::compiler {

/// The value of the document's "format" key.
inline constexpr const char* kReflectionJsonFormat = "facet-reflection";
/// The value of its "version" key: raised whenever a key changes meaning or goes away (adding keys does not).
inline constexpr int kReflectionJsonVersion = 1;

/// The JSON text for `program` (one object, ending with a newline). `source` names the module file.
std::string reflectionJson(const CompiledProgram& program, const std::string& source);

}  // namespace facet::compiler
