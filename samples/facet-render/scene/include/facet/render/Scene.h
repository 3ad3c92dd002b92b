#pragma once
// The renderer's scene model: plain data with glm types, filled by the glTF loader (GltfLoader.h) or the
// procedural built-in scene (BuiltInScene.h). World space is right-handed with y up (glTF). All colors are
// linear except the texels of images flagged srgb.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace facet::render {

/// One interleaved vertex, the layout of the forward pass's VertexInput (locations 0..3, stride 48).
struct Vertex {
    glm::vec3 position;  ///< offset 0, object space
    glm::vec3 normal;    ///< offset 12, unit length; always present (flat normals computed when a file has none)
    glm::vec2 uv;        ///< offset 24, TEXCOORD_0 (zero when a file has none)
    glm::vec4 tangent;   ///< offset 32, xyz unit and orthogonal to normal, w = handedness (+1 or -1), as glTF
};
static_assert(sizeof(Vertex) == 48, "Vertex must match the shaders' 48-byte stride");
static_assert(offsetof(Vertex, normal) == 12 && offsetof(Vertex, uv) == 24 && offsetof(Vertex, tangent) == 32,
              "Vertex offsets must match the shaders' VertexInput");

/// An indexed triangle list with one material; strips and fans are converted to lists when loaded.
struct Primitive {
    std::vector<Vertex> vertices;   ///< every index is < vertices.size()
    std::vector<uint32_t> indices;  ///< three per triangle
    int32_t material = 0;           ///< index into Scene::materials (always valid)
};

/// A decoded texture image, tightly packed RGBA8, row 0 first (glTF's uv (0,0) is the first texel).
struct ImageData {
    std::string name;           ///< the glTF image's name or uri, or a procedural name
    uint32_t width = 0;         ///< texels
    uint32_t height = 0;        ///< texels
    std::vector<uint8_t> rgba8; ///< width * height * 4 bytes
    bool srgb = false;          ///< true for base color and emissive images (sample as sRGB), false for data maps
};

/// Which shading model a Material uses; selects the shader library's material type.
enum class MaterialKind {
    Standard,            ///< glTF metallic-roughness (StandardMaterialT<features()>); every field applies
    Lambertian,          ///< LambertianMaterial: albedo = baseColorFactor.rgb; textures and other factors unused
    TexturedLambertian,  ///< TexturedLambertian: albedo = baseColorTexture (sRGB) * baseColorFactor.rgb (tint)
    Glossy,              ///< GlossyMaterial: diffuse = baseColorFactor.rgb, f0 = mix(0.04, baseColorFactor.rgb,
                         ///< metallicFactor), roughness = roughnessFactor (constant GGX, no textures)
};

/// How a material's textures are sampled (one sampler per material, from its base color texture's sampler).
struct SamplerSettings {
    bool linear = true;    ///< linear magnification/minification filtering (false: nearest)
    bool mipmaps = true;   ///< mipmapped minification: a *_MIPMAP_* filter, or none given (glTF's "auto")
    bool repeat = true;    ///< repeat wrapping (false: clamp to edge; mirrored repeat is loaded as repeat)
};

/// A surface description. For Standard, the fields are glTF's pbrMetallicRoughness and friends; the other
/// kinds read only the fields named in MaterialKind. Texture fields are indices into Scene::images, -1 = none.
struct Material {
    std::string name;                                   ///< for messages and debugging
    MaterialKind kind = MaterialKind::Standard;         ///< the shading model
    glm::vec4 baseColorFactor{1.0f};                    ///< linear RGBA; alpha is the opacity under Mask and Blend
    float metallicFactor = 1.0f;                        ///< glTF default 1
    float roughnessFactor = 1.0f;                       ///< perceptual roughness, glTF default 1
    glm::vec3 emissiveFactor{0.0f};                     ///< linear emitted radiance (multiplies emissiveTexture)
    float normalScale = 1.0f;                           ///< scales the normal map's xy
    float occlusionStrength = 1.0f;                     ///< mix(1, occlusion, strength) on the ambient term
    int32_t baseColorTexture = -1;                      ///< sRGB image: rgb * baseColorFactor
    int32_t metallicRoughnessTexture = -1;              ///< linear image: G = roughness, B = metallic (glTF)
    int32_t normalTexture = -1;                         ///< linear image: tangent-space normal, 0..1 encoded
    int32_t occlusionTexture = -1;                      ///< linear image: R = ambient occlusion
    int32_t emissiveTexture = -1;                       ///< sRGB image: rgb * emissiveFactor
    SamplerSettings sampler;                            ///< shared by all of this material's textures
    bool doubleSided = false;                           ///< disables back-face culling
    /// glTF alphaMode: Opaque ignores alpha; Mask drops pixels whose alpha (factor * texture) is below
    /// alphaCutoff; Blend draws after the opaque draws, back to front, blended by alpha. Standard only.
    enum class AlphaMode { Opaque, Mask, Blend };
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;                           ///< glTF default 0.5 (Mask only)
    /// KHR_texture_transform of the material's textures: uv' = (dot(rows[0], (u, v, 1)), dot(rows[1], (u, v, 1))),
    /// offset * rotation * scale. One per material: the loader takes the base color texture's (else the first
    /// texture's) and warns when the others differ. Identity: no transform (no feature bit).
    std::array<glm::vec3, 2> uvTransform{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};

    /// Feature bits of StandardMaterialT: 1 base color tex, 2 metallic-roughness tex, 4 normal tex,
    /// 8 occlusion tex, 16 emissive (factor non-zero or texture present), 32 alpha mask, 64 alpha blend,
    /// 128 uv transform (not the identity).
    uint32_t features() const;
};

/// Standard feature bits (Material::features()).
inline constexpr uint32_t kFeatureBaseColorTexture = 1;
inline constexpr uint32_t kFeatureMetallicRoughnessTexture = 2;
inline constexpr uint32_t kFeatureNormalTexture = 4;
inline constexpr uint32_t kFeatureOcclusionTexture = 8;
inline constexpr uint32_t kFeatureEmissive = 16;
inline constexpr uint32_t kFeatureAlphaMask = 32;
inline constexpr uint32_t kFeatureAlphaBlend = 64;
inline constexpr uint32_t kFeatureUvTransform = 128;

/// A light in world space, KHR_lights_punctual semantics (placed by the node's world transform, shining
/// along the node's -Z), plus Quad (area emitter) and Ambient (uniform environment) for the built-in scene.
struct Light {
    /// The light's shape; selects the shader library's light type.
    enum class Type { Directional, Point, Spot, Quad, Ambient };
    Type type = Type::Directional;           ///< the shape
    glm::vec3 color{1.0f};                   ///< linear RGB
    float intensity = 1.0f;                  ///< lux (directional), candela (point, spot), nits (quad), 1 (ambient)
    float range = 0.0f;                      ///< point/spot: 0 = infinite (no window)
    float innerConeAngle = 0.0f;             ///< spot: radians from the axis, full intensity inside
    float outerConeAngle = 0.7853982f;       ///< spot: radians from the axis, zero outside (glTF default pi/4)
    glm::vec3 position{0.0f};                ///< point/spot: world position
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< directional/spot: world, unit, where the light travels
    std::array<glm::vec3, 4> corners{};      ///< quad: world; emits toward cross(c1 - c0, c3 - c0)
};

/// A view. position and view come from the node's world transform (camera looks along its -Z).
struct Camera {
    std::string name;             ///< the glTF camera's name
    glm::vec3 position{0.0f};     ///< world
    glm::mat4 view{1.0f};         ///< world to view (inverse of the node's world transform)
    bool perspective = true;      ///< false: orthographic (xmag, ymag)
    float yfov = 0.8f;            ///< perspective: vertical field of view, radians
    float aspectRatio = 0.0f;     ///< perspective: width / height; 0 = the viewport's
    float znear = 0.1f;           ///< near plane distance
    float zfar = 0.0f;            ///< far plane distance; 0 = infinite (perspective only)
    float xmag = 1.0f;            ///< orthographic: half width
    float ymag = 1.0f;            ///< orthographic: half height

    /// The projection matrix: OpenGL clip convention (right-handed, y up) with depth 0..1 (glm's RH_ZO); the
    /// renderer applies any API y flip itself. viewportAspect is used when aspectRatio is 0.
    glm::mat4 projection(float viewportAspect) const;
};

/// One primitive instance of the flattened node tree.
struct DrawItem {
    uint32_t primitive = 0;        ///< index into Scene::primitives
    glm::mat4 world{1.0f};         ///< object to world
    glm::mat4 normalMatrix{1.0f};  ///< inverse transpose of world
};

/// A whole scene, ready to upload: every index in it is valid.
struct Scene {
    std::string name;                   ///< the file's stem or the procedural scene's name
    std::vector<ImageData> images;      ///< textures, referenced by Material
    std::vector<Material> materials;    ///< never empty when primitives is not
    std::vector<Primitive> primitives;  ///< shared by any number of draws
    std::vector<DrawItem> draws;        ///< draw order = file order of the flattened node tree
    std::vector<Light> lights;          ///< may be empty for a file without lights (see addDefaultLights)
    std::vector<Camera> cameras;        ///< may be empty for a file without cameras (see defaultCamera)
    glm::vec3 boundsMin{0.0f};          ///< world-space bounds of all draws
    glm::vec3 boundsMax{0.0f};          ///< world-space bounds of all draws
    std::vector<std::string> warnings;  ///< what was ignored or replaced while loading, one line each

    /// Triangles drawn per frame: sum over draws of the primitive's indices / 3.
    size_t triangleCount() const;
};

/// The inverse transpose of a world matrix's upper 3x3, as a mat4 (for DrawItem::normalMatrix).
glm::mat4 normalMatrixOf(const glm::mat4& world);

/// Recomputes Scene::boundsMin/boundsMax from the draws (world-space corners of each primitive's box).
void computeBounds(Scene& scene);

}  // namespace facet::render
