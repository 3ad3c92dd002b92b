// Lighting environments: something that integrates any BxDF over the light it sends to a surface point.
// The punctual lights follow KHR_lights_punctual (intensity in candela for point and spot lights, lux for
// directional lights; linear color). Importers see the BxDF module too.
module lights;

__exported import bxdf;

// A lighting environment. `illuminate` is generic in the BxDF, so each (light, BxDF) pair is specialized.
interface ILightEnv {
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo);
};

// KHR_lights_punctual's range window: clamp(1 - (d / range)^4, 0, 1)^2, or 1 for an unlimited range (<= 0).
// A select, not a branch on the block's value alone: no library shader branches on block data alone
// (docs/shaderlib.md, "Branches on block data"; tests/shaderlib/BlockBranchTest.cpp).
float rangeWindow(float distance, float range) {
    float ratio = distance / max(range, 1e-6);
    float ratio2 = ratio * ratio;
    float window = saturate(1.0 - ratio2 * ratio2);
    return range <= 0.0 ? 1.0 : window * window;
}

// The radiant falloff of a point-like light at distance d: 1 / d^2 (d clamped away from zero) times the window.
float punctualAttenuation(float distance, float range) {
    float d = max(distance, 0.0001);
    return rangeWindow(distance, range) / (d * d);
}

// KHR_lights_punctual's smooth cone: t = saturate((cos - outer) / max(inner - outer, 1e-4)), squared.
float spotConeFactor(float3 towardsLight, float3 spotDirection, float innerConeCos, float outerConeCos) {
    float cosine = dot(-towardsLight, spotDirection);
    float t = saturate((cosine - outerConeCos) / max(innerConeCos - outerConeCos, 0.0001));
    return t * t;
}

// A light at infinity: `direction` is where its light travels (world space); irradiance color * intensity.
struct DirectionalLight : ILightEnv {
    float3 direction;
    float intensity;
    float3 color;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        float3 wi = -safeNormalize(direction);
        return (color * intensity) * bxdf.evaluate(wi, wo, geom);
    }
};

// A point light of `intensity` candela; `range` <= 0 means unlimited.
struct PointLight : ILightEnv {
    float3 position;
    float range;
    float3 color;
    float intensity;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        float3 delta = position - geom.position;
        float distance = length(delta);
        float3 wi = safeNormalize(delta);
        float3 radiance = color * (intensity * punctualAttenuation(distance, range));
        return radiance * bxdf.evaluate(wi, wo, geom);
    }
};

// A spot light at `position` shining along `direction`, full inside innerConeCos, dark outside outerConeCos.
struct SpotLight : ILightEnv {
    float3 position;
    float range;
    float3 direction;
    float intensity;
    float3 color;
    float innerConeCos;
    float outerConeCos;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        float3 delta = position - geom.position;
        float distance = length(delta);
        float3 wi = safeNormalize(delta);
        float cone = spotConeFactor(wi, safeNormalize(direction), innerConeCos, outerConeCos);
        float3 radiance = color * (intensity * punctualAttenuation(distance, range) * cone);
        return radiance * bxdf.evaluate(wi, wo, geom);
    }
};

// Uniform light from every direction, of radiance `color`: the BxDF's directional albedo times it.
struct AmbientLight : ILightEnv {
    float3 color;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return color * bxdf.ambient(wo, geom);
    }
};
