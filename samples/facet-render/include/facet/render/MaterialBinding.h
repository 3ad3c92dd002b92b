#pragma once
// Scene materials as shader-library material types: which type a material takes (StandardMaterialT with the
// material's feature bits, LambertianMaterial, TexturedLambertian, GlossyMaterial) and how its fields are
// written by path. Shared by the blocks and preprocessor designs, which use the library's material types.
#include <string>

#include "facet/render/GpuScene.h"
#include "facet/render/Scene.h"
#include "facet/rhi/reflect/BlockCursor.h"

namespace facet::render {

/// The library type expression of a material ("StandardMaterialT<5>", "TexturedLambertian", ...).
std::string materialTypeExpression(const Material& material);

/// Writes a material's factors, textures (defaults where it has none) and sampler at `cursor` (a value of
/// materialTypeExpression(material)).
Status fillMaterial(const rhi::reflect::BlockCursor& cursor, const Material& material, const GpuScene& gpu);

}  // namespace facet::render
