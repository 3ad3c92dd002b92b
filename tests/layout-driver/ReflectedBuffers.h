#pragma once
// What layout/ reports for a compiled shape, per buffer the driver will see: a block's uniform data, a
// ConstantBuffer's element (std140) or a StructuredBuffer's element (std430), each with every plain-data field
// by path (layout::UniformField, the same records reflection gives a block's uniform data) and where it binds
// on Vulkan and on GL.
#include <string>
#include <vector>

#include "ShapeCorpus.h"
#include "facet/compiler/Session.h"

namespace facet::layoutdriver {

enum class BufferKind { Uniform, Storage };

struct ReflectedBuffer {
    std::string label;  // for messages: "gShape (ParameterBlock data)"
    BufferKind kind = BufferKind::Uniform;
    uint32_t vkSet = 0;
    uint32_t vkBinding = 0;
    uint32_t glBinding = 0;  // the index in the GL class of `kind` (UBO binding point or SSBO binding)
    /// Uniform: the bytes a buffer needs (uniformSize); storage: the distance between array elements.
    uint32_t size = 0;
    uint32_t alignment = 1;  // of the buffer's struct: reflection rounds `size` up to it, a driver may not
    std::vector<compiler::layout::UniformField> fields;  // structs, arrays and elements included
};

struct CompiledShape {
    std::string code;             // the GLSL of the one kernel
    std::vector<uint32_t> spirv;  // Target::Spirv only
    std::vector<ReflectedBuffer> buffers;
    std::string blocks;  // for messages: every block and slot the program has
};

/// Loads the shape into `session`, specializes its entry point with the shape's type arguments, compiles it
/// for `target` and collects its data buffers. Storage buffers whose element is not a struct (the output) are
/// left out: they have no fields to compare.
/// A session for compiling shapes: the shader library's folders are on its search path, so shapes may import
/// the library's modules (the shaderlib-* shapes check the blocks the renderer binds).
compiler::SessionDesc shapeSessionDesc();

Result<CompiledShape> compileShape(compiler::Session& session, const Shape& shape, compiler::Target target);

/// The fields of a struct or array layout by path, flattened the way layout/ flattens a block's uniform data
/// (every node, array elements included), offsets from `base`.
void flattenFields(const compiler::layout::TypeLayout& node, const std::string& path, uint32_t base,
                   std::vector<compiler::layout::UniformField>& out);

}  // namespace facet::layoutdriver
