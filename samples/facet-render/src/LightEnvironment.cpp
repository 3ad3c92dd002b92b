#include "facet/render/LightEnvironment.h"

#include <cmath>

namespace facet::render {

using rhi::reflect::BlockCursor;

const char* lightTypeName(Light::Type type) {
    switch (type) {
        case Light::Type::Directional: return "DirectionalLight";
        case Light::Type::Point: return "PointLight";
        case Light::Type::Spot: return "SpotLight";
        case Light::Type::Quad: return "QuadLight";
        case Light::Type::Ambient: return "AmbientLight";
    }
    return "?";
}

LightEnvironment composeLightEnvironment(const Scene& scene) {
    LightEnvironment env;
    // A fixed kind order, so two scenes with the same light counts share one type (and one variant).
    const Light::Type kinds[] = {Light::Type::Ambient, Light::Type::Directional, Light::Type::Point,
                                 Light::Type::Spot, Light::Type::Quad};
    for (Light::Type kind : kinds) {
        LightGroup group;
        group.type = kind;
        for (uint32_t i = 0; i < scene.lights.size(); ++i)
            if (scene.lights[i].type == kind) group.lights.push_back(i);
        if (group.lights.empty()) continue;
        group.typeExpression = kind == Light::Type::Ambient
                                   ? "AmbientLight"
                                   : "LightArray<" + std::string(lightTypeName(kind)) + ", " +
                                         std::to_string(group.lights.size()) + ">";
        env.hasQuadLights |= kind == Light::Type::Quad;
        env.groups.push_back(std::move(group));
    }
    if (env.groups.empty()) {  // no light at all: a black ambient term keeps the type well formed
        LightGroup group;
        group.type = Light::Type::Ambient;
        group.typeExpression = "AmbientLight";
        env.groups.push_back(std::move(group));
    }
    // Right fold: LightPair<g0, LightPair<g1, g2>>; part i sits at tail^i.head, the last at tail^(n-1).
    const size_t n = env.groups.size();
    env.typeExpression = env.groups[n - 1].typeExpression;
    for (size_t i = n - 1; i-- > 0;) env.typeExpression = "LightPair<" + env.groups[i].typeExpression + ", " +
                                                         env.typeExpression + ">";
    for (size_t i = 0; i < n; ++i) {
        env.groups[i].path.assign(i, "tail");
        if (i + 1 < n) env.groups[i].path.push_back("head");
    }
    return env;
}

namespace {

Status setVec3(const BlockCursor& c, const glm::vec3& v) { return c.setFloats(&v.x, 3); }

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
        FACET_TRY(at["count"].set(int32_t(group.lights.size())));
        for (uint32_t j = 0; j < group.lights.size(); ++j)
            FACET_TRY(fillLight(at["lights"][j], scene.lights[group.lights[j]]));
    }
    return {};
}

}  // namespace facet::render
