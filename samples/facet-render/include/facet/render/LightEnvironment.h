#pragma once
// The scene's lights as one shader-library light-environment type, composed from the kinds the scene has
// (data driven, paper section 6.3) by the library's glue (shaderlib::lightEnvironmentParts: one light of a kind
// is the light itself, more a LightArray, ambient terms are summed into one AmbientLight, the parts nest as
// LightPair<first, LightPair<second, ...>>), with the scene's lights assigned to the parts, so a block of that
// type is filled by path.
#include <string>
#include <vector>

#include "facet/render/Scene.h"
#include "facet/rhi/reflect/BlockCursor.h"

namespace facet::render {

/// One part of the environment: every light of one kind.
struct LightGroup {
    Light::Type type = Light::Type::Point;
    std::vector<uint32_t> lights;  // indices into Scene::lights
    bool isArray = false;           // a LightArray (count and lights[i]) rather than one light
    std::vector<std::string> path;  // field steps from the environment's root ("tail", "head")
};

struct LightEnvironment {
    std::string typeExpression;  // the whole environment type
    std::vector<LightGroup> groups;
    bool hasQuadLights = false;  // the quad_light module must be loaded to name the type
};

/// The environment of a scene's lights (NoLights when the scene has none at all).
LightEnvironment composeLightEnvironment(const Scene& scene);

/// Writes one light's fields at `cursor` (a struct of the light's library type).
Status fillLight(const rhi::reflect::BlockCursor& cursor, const Light& light);
/// Writes every light of the environment under `root` (a value of environment.typeExpression).
Status fillLightEnvironment(const rhi::reflect::BlockCursor& root, const LightEnvironment& environment,
                            const Scene& scene);

}  // namespace facet::render
