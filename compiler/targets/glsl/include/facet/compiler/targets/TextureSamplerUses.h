#pragma once
// The (texture, sampler) pairs the code uses, computed from the generic lowered IR: the input of the GL
// combined-sampler pairing in layout/ (layout::TextureSamplerUse). It depends on every function of the loaded
// modules, never on one entry point, so a block's texture units are known before any variant is compiled.
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/layout/BlockBindingLayout.h"

namespace facet::compiler::targets {

/// Every Sample / SampleLevel / ... / Gather call names a texture and a sampler; Load, GetDimensions and
/// texture indexing name a texture alone. Each becomes a use relative to the struct the path starts from (a
/// method's `this`, a ParameterBlock's element type) or, for loose globals, to no owner. A texture indexed by
/// a run-time index gives a use per element (paired with the sampler element of the same index when the
/// sampler sits in the same array). Paths through generic types, or through resource parameters of ordinary
/// functions, give no use (the pairing then gives those textures units without a sampler).
layout::TextureSamplerUses collectTextureSamplerUses(const ir::Module& generic);

}  // namespace facet::compiler::targets
