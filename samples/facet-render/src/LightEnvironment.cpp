#include "facet/render/LightEnvironment.h"

#include <cmath>

#include "DesignSupport.h"
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::render {

using rhi::reflect::BlockCursor;

namespace {

Light::Type typeOf(shaderlib::LightKind kind) {
    switch (kind) {
        case shaderlib::LightKind::Directional: return Light::Type::Directional;
        case shaderlib::LightKind::Point: return Light::Type::Point;
        case shaderlib::LightKind::Spot: return Light::Type::Spot;
        case shaderlib::LightKind::Quad: return Light::Type::Quad;
        case shaderlib::LightKind::Ambient: return Light::Type::Ambient;
    }
    return Light::Type::Ambient;
}

std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> steps;
    size_t start = 0;
    while (start < path.size()) {
        size_t dot = path.find('.', start);
        if (dot == std::string::npos) dot = path.size();
        steps.push_back(path.substr(start, dot - start));
        start = dot + 1;
    }
    return steps;
}

}  // namespace

LightEnvironment composeLightEnvironment(const Scene& scene) {
    shaderlib::LightCounts counts;
    for (const Light& light : scene.lights) switch (light.type) {
            case Light::Type::Directional: ++counts.directional; break;
            case Light::Type::Point: ++counts.point; break;
            case Light::Type::Spot: ++counts.spot; break;
            case Light::Type::Quad: ++counts.quad; break;
            case Light::Type::Ambient: counts.ambient = true; break;
        }
    LightEnvironment env;
    env.typeExpression = shaderlib::lightEnvironmentType(counts);
    env.hasQuadLights = shaderlib::lightEnvironmentUsesQuadLights(counts);
    for (const shaderlib::LightEnvironmentPart& part : shaderlib::lightEnvironmentParts(counts)) {
        LightGroup group;
        group.type = typeOf(part.kind);
        for (uint32_t i = 0; i < scene.lights.size(); ++i)
            if (scene.lights[i].type == group.type) group.lights.push_back(i);
        group.isArray = part.isArray;
        group.path = splitPath(part.path);
        env.groups.push_back(std::move(group));
    }
    return env;
}

namespace {


}  // namespace

Status fillLight(const BlockCursor& c, const Light& light) {
    switch (light.type) {
        case Light::Type::Directional:
            FACET_TRY(setVec3(c["direction"], light.direction));
            FACET_TRY(c["intensity"].set(light.intensity));
            return setVec3(c["color"], light.color);
        case Light::Type::Point:
            FACET_TRY(setVec3(c["position"], light.position));
            FACET_TRY(c["range"].set(light.range));
            FACET_TRY(setVec3(c["color"], light.color));
            return c["intensity"].set(light.intensity);
        case Light::Type::Spot:
            FACET_TRY(setVec3(c["position"], light.position));
            FACET_TRY(c["range"].set(light.range));
            FACET_TRY(setVec3(c["direction"], light.direction));
            FACET_TRY(c["intensity"].set(light.intensity));
            FACET_TRY(setVec3(c["color"], light.color));
            FACET_TRY(c["innerConeCos"].set(float(std::cos(light.innerConeAngle))));
            return c["outerConeCos"].set(float(std::cos(light.outerConeAngle)));
        case Light::Type::Quad:
            for (uint32_t i = 0; i < 4; ++i) FACET_TRY(setVec3(c["corners"][i], light.corners[i]));
            FACET_TRY(setVec3(c["color"], light.color));
            return c["intensity"].set(light.intensity);
        case Light::Type::Ambient:
            return setVec3(c["color"], light.color * light.intensity);
    }
    return makeError("unknown light type");
}

Status fillLightEnvironment(const BlockCursor& root, const LightEnvironment& env, const Scene& scene) {
    for (const LightGroup& group : env.groups) {
        BlockCursor at = root;
        for (const std::string& step : group.path) at = at[step];
        if (group.type == Light::Type::Ambient) {
            glm::vec3 sum(0.0f);  // every ambient light of the scene in one term
            for (uint32_t i : group.lights) sum += scene.lights[i].color * scene.lights[i].intensity;
            FACET_TRY(setVec3(at["color"], sum));
            continue;
        }
        if (!group.isArray) {
            FACET_TRY(fillLight(at, scene.lights[group.lights.at(0)]));
            continue;
        }
        FACET_TRY(at["count"].set(int32_t(group.lights.size())));
        for (uint32_t j = 0; j < group.lights.size(); ++j)
            FACET_TRY(fillLight(at["lights"][j], scene.lights[group.lights[j]]));
    }
    return {};
}

}  // namespace facet::render
