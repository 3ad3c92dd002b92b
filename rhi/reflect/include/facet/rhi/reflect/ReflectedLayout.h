#pragma once
// The glue from the compiler's reflection to the RHI: a reflected block layout (compiler::layout::
// BlockBindingLayout, docs/layout.md "Blocks") as the rhi::BlockLayoutDesc a device creates a BlockLayout from.
// The two are field-for-field mirrors; this is the one place that knows both, so the compiler never includes
// rhi/ and the RHI's core never includes the compiler (docs/architecture.md, "Layering").
#include <vector>

#include "facet/common/Result.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"
#include "facet/rhi/BlockLayout.h"

namespace facet::rhi::reflect {

/// The RHI description of one reflected block. Fails, naming the slot, for what the RHI cannot express yet
/// (texture shapes other than 2D and cube).
Result<BlockLayoutDesc> toBlockLayoutDesc(const compiler::layout::BlockBindingLayout& block);

/// The descriptions of every block of a program, in block order (block i is Vulkan set i; GL ranges follow).
Result<std::vector<BlockLayoutDesc>> toBlockLayoutDescs(const compiler::layout::ProgramBindingLayout& program);

}  // namespace facet::rhi::reflect
