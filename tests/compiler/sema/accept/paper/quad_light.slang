// The paper's listing 8: an area light whose integration depends on the BxDF (linearly transformed cosines
// for the ones that support it). This is the only module that knows about quad lights: it extends IBxDF with
// the requirement, and each BxDF with its implementation, without touching bxdf.slang.
module quad_light;

import lights;

struct QuadLight;

interface IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo);
};

// Every BxDF must now accept quad lights; generic code bounded by IBxDF may call acceptQuadLight.
extension IBxDF : IAcceptQuadLight {}

struct QuadLight : ILightEnv {
    float3 vertices[4];
    float3 intensity;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return bxdf.acceptQuadLight(this, geom, wo);
    }
};

// The polygon's irradiance through a 3x3 transform of the cosine lobe (a sketch of LTC evaluation: the
// edge integrals of the transformed polygon).
float3 LTC_Evaluate(QuadLight light, SurfaceGeometry geom, float3 wo, float3x3 transform) {
    float sum = 0;
    [unroll]
    for (int i = 0; i < 4; i++) {
        float3 a = normalize(mul(transform, light.vertices[i] - geom.position));
        float3 b = normalize(mul(transform, light.vertices[(i + 1) % 4] - geom.position));
        float theta = acos(clamp(dot(a, b), -1.0, 1.0));
        sum += cross(a, b).z * (theta / max(sin(theta), 1e-4));
    }
    return light.intensity * max(sum, 0.0) / (2.0 * kPi);
}

static const float3x3 kIdentity = float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1);

extension Lambertian : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return albedo / kPi * LTC_Evaluate(light, geom, wo, kIdentity);
    }
};

extension DisneyBRDF : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        // The diffuse lobe only: a fitted LTC table for the GGX lobe would replace the identity here.
        return baseColor * (1.0 - metallic) / kPi * LTC_Evaluate(light, geom, wo, kIdentity);
    }
};
