#pragma once
// LegalizeResources: GLSL cannot keep resources (textures, samplers, buffers, images) in structs, pass them
// to functions or put them in uniform blocks. After this pass, in the functions the entry point reaches:
//   - every resource the code uses is a global of its own, named by its path in its block with `_` for `.`
//     (`material_albedoMap`, `lights_head_shadowMap`), recorded with its block and slot in the result;
//     an array of structs holding resources becomes a resource array indexed by the same (flattened) index;
//   - the entry point's uniform parameters are globals (named as the parameters);
//   - the plain data of a ParameterBlock<T> / ConstantBuffer<U> is a global of type T / U (recorded as a
//     uniform block in the result); `cbuffer` members and loose uniforms stay globals of their own;
//   - a function that took a value holding resources is specialized per actual resource path: such a
//     parameter keeps only its data (it is dropped when the type has none) and every array index on the path
//     becomes an extra `int` parameter;
//   - the struct types that held resources keep only their data fields (field indices renumbered); a struct
//     left without fields has no StructDef any more (no value of it remains).
// Unreachable functions keep their old form: run removeDeadCode after it. What it cannot express (copying a
// resource-holding value into a mutable local, returning one, arrays of ParameterBlocks) is reported
// E0002 at its location.
#include <string>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/passes/IrUtil.h"

namespace facet::compiler::passes {

/// The name of the implicit block of loose parameters (layout::kLooseBlockName).
inline constexpr const char* kLooseBlock = "$Globals";

/// A resource global: slot `slot` (a dotted path) of the program block whose parameterName is `block`.
struct ResourceGlobal {
    ir::Global* global = nullptr;
    std::string block;
    std::string slot;
};

/// A uniform block global: the plain data of block `block` (slot empty), or its UniformBuffer slot `slot`
/// (a ConstantBuffer<U>).
struct UniformBlockGlobal {
    ir::Global* global = nullptr;
    std::string block;
    std::string slot;
};

struct ResourceLegalization {
    std::vector<ResourceGlobal> resources;
    std::vector<UniformBlockGlobal> uniformBlocks;
    const ResourceGlobal* findResource(const ir::Global* g) const;
    const UniformBlockGlobal* findUniformBlock(const ir::Global* g) const;
};

/// Legalizes `entry` and everything it reaches, in place. Returns false when it reported an error.
bool legalizeResources(ir::Module& module, ir::Function& entry, TypeSource& types, ResourceLegalization& out,
                       DiagnosticSink& diagnostics);

}  // namespace facet::compiler::passes
