#pragma once
// glTF images, textures, samplers and metallic-roughness materials into Scene::images and Scene::materials.
#include <string>

#include <tiny_gltf.h>

#include "facet/common/Result.h"
#include "facet/render/Scene.h"

namespace facet::render {

/// tinygltf image callback: decodes PNG/JPEG bytes to RGBA8 with stb, refusing absurd dimensions. A failure
/// is a warning and leaves the image empty (the loader then drops the texture), so it always returns true.
bool decodeGltfImage(tinygltf::Image* image, const int imageIndex, std::string* error, std::string* warning,
                     int requestedWidth, int requestedHeight, const unsigned char* bytes, int size, void* user);

/// Converts every material (and the images its textures use, once per color space). Indices that do not
/// exist are errors; undecodable images, texture transforms and material extensions are warnings.
Status convertMaterials(const tinygltf::Model& model, Scene& scene);

/// Appends the glTF default material (white, metallic 1, roughness 1) and returns its index.
int32_t appendDefaultMaterial(Scene& scene);

}  // namespace facet::render
