#pragma once
// The C++ side of the shader library (shaderlib/, docs/shaderlib.md): where its modules are, the type
// expressions a renderer specializes the designs with, and the preprocessor design's prelude. The glue only
// composes strings; the compiler resolves them (Session::findType), so it needs no knowledge of a module's code.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "facet/common/Result.h"

namespace facet::shaderlib {

/// StandardMaterialT's kFeatures bits (the uber design's UberMaterial.flags use the same values).
inline constexpr uint32_t kBaseColorTexture = 1;
inline constexpr uint32_t kMetallicRoughnessTexture = 2;
inline constexpr uint32_t kNormalTexture = 4;
inline constexpr uint32_t kOcclusionTexture = 8;
inline constexpr uint32_t kEmissive = 16;
inline constexpr uint32_t kAlphaMask = 32;
inline constexpr uint32_t kAlphaBlend = 64;
inline constexpr uint32_t kUvTransform = 128;
inline constexpr uint32_t kAllStandardFeatures = 255;  // every bit there is (mask and blend exclude each other)

/// The uber design's layer tags (UberLayer.tag).
inline constexpr int32_t kUberLayerLambertian = 0;
inline constexpr int32_t kUberLayerGgxSpecular = 1;
inline constexpr int32_t kUberLayerMetallicRoughness = 2;

/// The uber design's light tags (UberLight.tag).
inline constexpr int32_t kUberLightDirectional = 0;
inline constexpr int32_t kUberLightPoint = 1;
inline constexpr int32_t kUberLightSpot = 2;
inline constexpr int32_t kUberLightAmbient = 3;
inline constexpr int32_t kUberLightQuad = 4;

/// Capacities of the uber design's arrays.
inline constexpr uint32_t kMaxUberLayers = 4;
inline constexpr uint32_t kMaxUberLights = 32;

/// The absolute path of the library's source folder (shaderlib/ of the source tree).
std::string shaderLibraryRoot();

/// The folders a Session searches for the library's modules (brdf, materials, lights, scene, designs), absolute.
std::vector<std::string> shaderLibrarySearchPaths();

/// Absolute paths of the three designs' files.
std::string forwardDesignPath();
std::string uberDesignPath();
std::string preprocessorDesignPath();

/// "StandardMaterialT<5>" for features 5; bits above kAllStandardFeatures are dropped.
std::string standardMaterialType(uint32_t features);

/// How many lights of each kind a scene has.
struct LightCounts {
    uint32_t directional = 0;
    uint32_t point = 0;
    uint32_t spot = 0;
    uint32_t quad = 0;
    bool ambient = false;
};

/// The kinds of light, in the order lightEnvironmentType nests them.
enum class LightKind : uint8_t { Directional, Point, Spot, Quad, Ambient };

/// The library struct of a kind: "DirectionalLight", "PointLight", "SpotLight", "QuadLight", "AmbientLight".
const char* lightKindTypeName(LightKind kind);

/// One kind present in a light environment and where its lights live in the environment's block.
struct LightEnvironmentPart {
    LightKind kind = LightKind::Directional;
    uint32_t count = 0;      // lights of this kind (1 for ambient)
    bool isArray = false;    // a LightArray<T, count> (count > 1): fill `path + ".count"` and `lightPath(i)`
    std::string type;        // "PointLight" or "LightArray<PointLight, 4>"
    std::string path;        // field path from the block's root: "", "head", "tail.head", "tail.tail" ...

    /// The path of light i of this part: `path` itself for a single light, else `path.lights[i]` (no leading
    /// dot when path is empty).
    std::string lightPath(uint32_t i) const;
    /// The path of the array's live count (`path.count`); only for isArray.
    std::string countPath() const;
};

/// The kinds present, in nesting order (directional, point, spot, quad, ambient), with their types and paths.
std::vector<LightEnvironmentPart> lightEnvironmentParts(const LightCounts& counts);

/// A deterministic type expression of only the kinds present: one light of a kind is the light itself, more
/// are a LightArray of exactly that many, ambient is one AmbientLight; the parts are nested to the right in
/// LightPairs (LightPair<A, LightPair<B, C>>). No light at all is "NoLights".
std::string lightEnvironmentType(const LightCounts& counts);

/// Whether the environment needs the quad_light module (the preprocessor design's USE_QUAD_LIGHTS).
bool lightEnvironmentUsesQuadLights(const LightCounts& counts);

/// The preprocessor design's prelude: `#define MATERIAL_TYPE ...`, `#define LIGHT_ENV_TYPE ...` and, when
/// useQuadLights, `#define USE_QUAD_LIGHTS 1`, one per line.
std::string preprocessorPrelude(std::string_view materialType, std::string_view lightEnvironment, bool useQuadLights);

/// The prelude followed by preprocessor.slang's text: what Session::loadModuleFromSource takes. Fails when
/// the file cannot be read.
Result<std::string> preprocessorSource(std::string_view materialType, std::string_view lightEnvironment,
                                       bool useQuadLights);

}  // namespace facet::shaderlib
