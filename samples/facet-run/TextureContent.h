#pragma once
// The texels of a //TEST_INPUT texture, made exactly as Slang's harness makes them (generateTextureDataRGB8 and
// generateTextureData in tools/render-test/shader-input-layout.cpp): RGBA8 words per content kind, converted
// to the texture's format (float formats take each 8-bit channel / 255). One image per (layer, mip level),
// layers outermost (a cube has 6 layers per array element).
#include <cstdint>
#include <string>
#include <vector>

#include "TestDirectives.h"
#include "facet/common/Result.h"
#include "facet/rhi/Types.h"

namespace facet::run {

struct TextureImage {
    uint32_t layer = 0;
    uint32_t mip = 0;
    std::vector<uint8_t> bytes;  // width * height * depth texels of the format
};

/// The mip levels Slang makes: mipMaps=0 is the whole chain (log2(size) + 1 levels), more is clamped to it.
uint32_t mipLevelCount(const TextureInput& texture);

/// Slang's RGBA8 word of texel (x, y, z) of a level `size` texels wide.
uint32_t contentTexel(TextureContent content, int x, int y, int z, int size);

/// The images of `texture` in `format` (RGBA8Unorm/Srgb, RGBA16Float, RGBA32Float, R32Float, Depth32Float;
/// R32Uint takes zero or one only, as 0 or 1). An unsupported combination is an error.
Result<std::vector<TextureImage>> makeTextureImages(const TextureInput& texture, rhi::Format format, uint32_t mipLevels);

/// Slang's format names (gfx / slang-rhi: R8G8B8A8_UNORM, R32_FLOAT, ...; the older RGBA_Unorm_UInt8, R_Float32,
/// R_UInt32) and facet-run's earlier ones (R32Uint, RGBA32Float) as RHI formats; Undefined if the RHI has none.
rhi::Format formatFromSlangName(const std::string& name);

}  // namespace facet::run
