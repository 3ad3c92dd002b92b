#pragma once
// Small procedural textures for the built-in scene (64x64 by default), one per Standard texture slot.
#include <cstdint>

#include "facet/render/Scene.h"

namespace facet::render {

/// An sRGB checkerboard of two colors (8x8 cells).
ImageData makeCheckerTexture(uint32_t size, const glm::vec3& colorA, const glm::vec3& colorB);

/// A linear tangent-space normal map of round bumps (a 4x4 grid of hemispherical domes).
ImageData makeBumpNormalTexture(uint32_t size);

/// A linear metallic-roughness map (glTF channels: G roughness, B metallic): horizontal stripes of metal,
/// vertical roughness gradient.
ImageData makeMetallicRoughnessTexture(uint32_t size);

/// An sRGB emissive pattern: thin bright grid lines on black.
ImageData makeEmissiveTexture(uint32_t size);

/// A linear occlusion map (R): darker toward the cells' edges, as in creases.
ImageData makeOcclusionTexture(uint32_t size);

/// sRGB pale green with round holes on a 4x4 grid: alpha 0 inside the holes, 1 elsewhere (an alpha-mask cutout).
ImageData makeCutoutTexture(uint32_t size);

}  // namespace facet::render
