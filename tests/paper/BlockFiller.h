#pragma once
// Fills a parameter block from its reflected layout alone, the way a data-driven renderer would: every plain
// data leaf gets a value derived from its path (so each backend receives the same bytes), integer counts
// take `count`, textures get the given texture, samplers the given sampler. Nothing here knows the block's
// type, so the same code fills a material, a camera or any light environment.
#include <string>

#include "facet/compiler/layout/BlockBindingLayout.h"
#include "facet/rhi/Rhi.h"

namespace facet::test {

struct FillValues {
    rhi::Ref<rhi::Texture> texture;
    rhi::Ref<rhi::Sampler> sampler;
    int32_t count = 2;  // integer fields (LightArray::count)
};

/// A float in [0.2, 1] from a path and component: stable across runs and backends.
float valueForPath(const std::string& path, uint32_t component);

/// Writes every uniform leaf and every slot of `block` (whose layout was made from `reflected`), then commits.
Status fillBlock(rhi::ParameterBlock& block, const compiler::layout::BlockBindingLayout& reflected,
                 const FillValues& values);

}  // namespace facet::test
