#pragma once
// Mip levels for a scene image, made on the CPU at load: each level is the 2x2 box average of the one above,
// in linear light for sRGB images (averaging sRGB codes darkens: black and white give 128, not 188), in the
// stored values for data maps. An odd last row or column is dropped, as glGenerateMipmap and vkCmdBlitImage
// with a linear filter do, so every driver samples the same texels.
#include <cstdint>
#include <vector>

#include "facet/render/Scene.h"

namespace facet::render {

struct MipLevel {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba8;  ///< width * height * 4 bytes
};

/// Levels in a full chain for a width x height image: 1 + floor(log2(max(width, height))).
uint32_t mipLevelCount(uint32_t width, uint32_t height);

/// Levels 1 .. mipLevelCount - 1 of `image` (level 0 is the image itself); empty for a 1x1 image.
std::vector<MipLevel> buildMipChain(const ImageData& image);

}  // namespace facet::render
