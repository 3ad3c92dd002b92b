#pragma once
// What the two shapes of the reflection JSON share (docs/reflection-json.md): ReflectionJson.cpp writes the
// document and Facet's shape; SlangShapeJson.cpp writes slangc's shape (`parameters` with `binding: {kind,
// index, ...}` and type layouts, Facet's GL bindings under an extra "facet:gl" key).
#include <string_view>

#include "JsonWriter.h"
#include "facet/compiler/Session.h"

namespace facet::compiler::reflection {

/// The key of a GL binding class: "uniformBuffer", "textureUnit", "storageBuffer", "imageUnit".
const char* glClassKey(layout::GlBindingClass c);
/// `key: { uniformBuffer, textureUnit, storageBuffer, imageUnit }` from one value per GL binding class.
void writeGlBases(JsonWriter& json, std::string_view key, const uint32_t* values);

/// Writes `"parameters": [...]` in slangc's shape: the program's global parameters (entryPoint -1), or the
/// uniform parameters of entry point `entryPoint` (slangc writes an entry's array only when it has any;
/// `always` writes an empty one too).
void writeSlangParameters(JsonWriter& json, const CompiledProgram& program, int entryPoint, bool always);

}  // namespace facet::compiler::reflection
