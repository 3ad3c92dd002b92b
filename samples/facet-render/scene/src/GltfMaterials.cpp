// Materials, textures and images. Scene images are created per (glTF image, color space) on first use, so
// an image used both as color and as data is uploaded twice rather than sampled in the wrong space.
#include "GltfMaterials.h"

#include <cmath>
#include <map>

#include <stb_image.h>

namespace facet::render {

namespace {

constexpr int kMaxImageSide = 16384;
constexpr uint64_t kMaxImagePixels = uint64_t(1) << 25;  // 128 MiB of RGBA8 at most per image

class MaterialConverter {
public:
    MaterialConverter(const tinygltf::Model& model, Scene& scene) : m_model(model), m_scene(scene) {}

    Status convert() {
        for (size_t i = 0; i < m_model.materials.size(); ++i) {
            const tinygltf::Material& src = m_model.materials[i];
            Material m;
            m.name = src.name.empty() ? "material " + std::to_string(i) : src.name;
            m_transforms.clear();
            m_where = "material '" + m.name + "'";
            const auto& pbr = src.pbrMetallicRoughness;
            for (int c = 0; c < 4 && c < int(pbr.baseColorFactor.size()); ++c) m.baseColorFactor[c] = float(pbr.baseColorFactor[c]);
            m.metallicFactor = float(pbr.metallicFactor);
            m.roughnessFactor = float(pbr.roughnessFactor);
            for (int c = 0; c < 3 && c < int(src.emissiveFactor.size()); ++c) m.emissiveFactor[c] = float(src.emissiveFactor[c]);
            m.normalScale = float(src.normalTexture.scale);
            m.occlusionStrength = float(src.occlusionTexture.strength);
            m.doubleSided = src.doubleSided;

            auto base = texture(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions, true, "baseColorTexture", &m.sampler);
            FACET_TRY(base);
            m.baseColorTexture = *base;
            auto mr = texture(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord, pbr.metallicRoughnessTexture.extensions, false, "metallicRoughnessTexture", nullptr);
            FACET_TRY(mr);
            m.metallicRoughnessTexture = *mr;
            auto normal = texture(src.normalTexture.index, src.normalTexture.texCoord, src.normalTexture.extensions, false, "normalTexture", nullptr);
            FACET_TRY(normal);
            m.normalTexture = *normal;
            auto occlusion = texture(src.occlusionTexture.index, src.occlusionTexture.texCoord, src.occlusionTexture.extensions, false, "occlusionTexture", nullptr);
            FACET_TRY(occlusion);
            m.occlusionTexture = *occlusion;
            auto emissive = texture(src.emissiveTexture.index, src.emissiveTexture.texCoord, src.emissiveTexture.extensions, true, "emissiveTexture", nullptr);
            FACET_TRY(emissive);
            m.emissiveTexture = *emissive;
            // Without a base color texture, the sampler comes from the first texture there is.
            if (m.baseColorTexture < 0) {
                for (int t : {pbr.metallicRoughnessTexture.index, src.normalTexture.index, src.occlusionTexture.index,
                              src.emissiveTexture.index})
                    if (t >= 0) { m.sampler = samplerOf(t); break; }
            }
            if (src.alphaMode == "MASK") m.alphaMode = Material::AlphaMode::Mask;
            else if (src.alphaMode == "BLEND") m.alphaMode = Material::AlphaMode::Blend;
            else if (src.alphaMode != "OPAQUE" && !src.alphaMode.empty())
                warn(m_where + ": alphaMode " + src.alphaMode + " is not glTF's; rendered opaque");
            m.alphaCutoff = float(src.alphaCutoff);
            m.uvTransform = materialUvTransform();
            for (const auto& [name, value] : src.extensions) {
                // The one material extension the loader applies: it only scales the emissive factor.
                if (name == "KHR_materials_emissive_strength" && value.IsObject() && value.Has("emissiveStrength") &&
                    value.Get("emissiveStrength").IsNumber()) {
                    m.emissiveFactor *= float(value.Get("emissiveStrength").GetNumberAsDouble());
                    continue;
                }
                warn(m_where + ": extension " + name + " ignored");
            }
            m_scene.materials.push_back(std::move(m));
        }
        return Status::success();
    }

private:
    using UvTransform = std::array<glm::vec3, 2>;
    static constexpr UvTransform kIdentity{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};

    void warn(const std::string& message) { m_scene.warnings.push_back(message); }

    /// KHR_texture_transform (schema-checked already): offset * rotation * scale as two rows. The spec's
    /// rotation matrix is [cos, sin; -sin, cos] applied to uv.
    static UvTransform transformOf(const tinygltf::Value& ext) {
        auto number = [&](const tinygltf::Value& v, double fallback) { return v.IsNumber() ? v.GetNumberAsDouble() : fallback; };
        auto pair = [&](const char* key, double fallback, int i) {
            return ext.Has(key) && ext.Get(key).IsArray() && ext.Get(key).ArrayLen() == 2
                       ? float(number(ext.Get(key).Get(i), fallback))
                       : float(fallback);
        };
        const float ox = pair("offset", 0.0, 0), oy = pair("offset", 0.0, 1);
        const float sx = pair("scale", 1.0, 0), sy = pair("scale", 1.0, 1);
        const float r = ext.Has("rotation") ? float(number(ext.Get("rotation"), 0.0)) : 0.0f;
        const float c = std::cos(r), s = std::sin(r);
        return {glm::vec3(c * sx, s * sy, ox), glm::vec3(-s * sx, c * sy, oy)};
    }

    /// The material's one uv transform (see Material::uvTransform): the base color texture's, else its first
    /// texture's (identity for a texture without the extension); a warning when its textures disagree.
    UvTransform materialUvTransform() {
        if (m_transforms.empty()) return kIdentity;
        UvTransform chosen = m_transforms.front().second;
        for (const auto& [slot, t] : m_transforms)
            if (slot == std::string("baseColorTexture")) chosen = t;
        for (const auto& [slot, t] : m_transforms)
            if (t != chosen) {
                warn(m_where + ": its textures have different KHR_texture_transforms; " + slot +
                     " uses the base color texture's (one transform per material)");
                break;
            }
        return chosen;
    }

    SamplerSettings samplerOf(int textureIndex) const {
        SamplerSettings s;
        int sampler = m_model.textures[size_t(textureIndex)].sampler;
        if (sampler < 0 || size_t(sampler) >= m_model.samplers.size()) return s;
        const tinygltf::Sampler& src = m_model.samplers[size_t(sampler)];
        s.linear = src.magFilter != TINYGLTF_TEXTURE_FILTER_NEAREST;
        // An undefined minFilter (-1) is glTF's "auto": mipmapped. NEAREST and LINEAR read the base level only.
        s.mipmaps = src.minFilter < 0 || (src.minFilter >= TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST &&
                                          src.minFilter <= TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR);
        s.repeat = src.wrapS != TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        return s;
    }

    // The scene image index for a material's texture slot, -1 when absent or unusable.
    Result<int32_t> texture(int index, int texCoord, const tinygltf::ExtensionMap& extensions, bool srgb,
                            const char* slot, SamplerSettings* sampler) {
        if (index < 0) return int32_t(-1);
        std::string where = m_where + " " + slot;
        if (size_t(index) >= m_model.textures.size())
            return makeError("texture " + std::to_string(index) + " does not exist (" + where + ")");
        for (const auto& [name, value] : extensions) {
            if (name == "KHR_texture_transform" && value.IsObject()) {
                if (value.Has("texCoord")) warn(where + ": KHR_texture_transform texCoord is not loaded, TEXCOORD_0 used");
                m_transforms.push_back({slot, transformOf(value)});
            } else {
                warn(where + ": extension " + name + " ignored");
            }
        }
        if (!extensions.count("KHR_texture_transform")) m_transforms.push_back({slot, kIdentity});
        if (texCoord != 0) warn(where + ": TEXCOORD_" + std::to_string(texCoord) + " is not loaded, TEXCOORD_0 used");
        const tinygltf::Texture& tex = m_model.textures[size_t(index)];
        if (tex.sampler >= 0 && size_t(tex.sampler) >= m_model.samplers.size())
            return makeError("sampler " + std::to_string(tex.sampler) + " does not exist (" + where + ")");
        if (tex.source < 0) {
            warn(where + ": texture " + std::to_string(index) + " has no PNG/JPEG source (extension image?); dropped");
            return int32_t(-1);
        }
        if (size_t(tex.source) >= m_model.images.size())
            return makeError("image " + std::to_string(tex.source) + " does not exist (" + where + ")");
        if (sampler) *sampler = samplerOf(index);
        auto key = std::make_pair(tex.source, srgb);
        if (auto it = m_images.find(key); it != m_images.end()) return it->second;
        const tinygltf::Image& src = m_model.images[size_t(tex.source)];
        std::string name = !src.name.empty() ? src.name : !src.uri.empty() && src.uri.rfind("data:", 0) != 0 ? src.uri : "image " + std::to_string(tex.source);
        int32_t result = -1;
        if (src.image.empty() || src.width <= 0 || src.height <= 0 || src.component != 4 || src.bits != 8 ||
            src.image.size() != size_t(src.width) * size_t(src.height) * 4) {
            warn(where + ": image '" + name + "' could not be loaded; the material uses its factor alone");
        } else {
            ImageData image;
            image.name = name;
            image.width = uint32_t(src.width);
            image.height = uint32_t(src.height);
            image.rgba8 = src.image;
            image.srgb = srgb;
            m_scene.images.push_back(std::move(image));
            result = int32_t(m_scene.images.size() - 1);
        }
        m_images[key] = result;
        return result;
    }

    const tinygltf::Model& m_model;
    Scene& m_scene;
    std::string m_where;
    std::map<std::pair<int, bool>, int32_t> m_images;
    std::vector<std::pair<const char*, UvTransform>> m_transforms;  // per texture slot of the current material
};

}  // namespace

bool decodeGltfImage(tinygltf::Image* image, const int imageIndex, std::string* /*error*/, std::string* warning,
                     int /*requestedWidth*/, int /*requestedHeight*/, const unsigned char* bytes, int size, void*) {
    auto fail = [&](const std::string& why) {
        if (warning) *warning += "image " + std::to_string(imageIndex) + " ('" + image->name + "'): " + why + "\n";
        return true;  // a bad image is not a bad file: the texture is dropped later
    };
    int width = 0, height = 0, channels = 0;
    if (size <= 0 || !stbi_info_from_memory(bytes, size, &width, &height, &channels))
        return fail(std::string("not a decodable PNG/JPEG (") + (stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")");
    if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide ||
        uint64_t(width) * uint64_t(height) > kMaxImagePixels)
        return fail(std::to_string(width) + "x" + std::to_string(height) + " is larger than supported");
    stbi_uc* pixels = stbi_load_from_memory(bytes, size, &width, &height, &channels, 4);
    if (!pixels) return fail(std::string("decoding failed (") + (stbi_failure_reason() ? stbi_failure_reason() : "unknown") + ")");
    image->width = width;
    image->height = height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + size_t(width) * size_t(height) * 4);
    stbi_image_free(pixels);
    return true;
}

Status convertMaterials(const tinygltf::Model& model, Scene& scene) {
    return MaterialConverter(model, scene).convert();
}

int32_t appendDefaultMaterial(Scene& scene) {
    Material m;
    m.name = "default";
    m.kind = MaterialKind::Standard;
    scene.materials.push_back(m);
    return int32_t(scene.materials.size() - 1);
}

}  // namespace facet::render
