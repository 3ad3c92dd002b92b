// The paper's listing 6: a lighting environment integrates a BxDF (any BxDF: the method is generic) over
// the light it emits. Importers of this module see the BxDF module too (`__exported import`).
module lights;

__exported import bxdf;

interface ILightEnv {
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo);
};

// One light sample's contribution: radiance times BxDF times the cosine at the surface.
float3 integrateSingleRay<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo, LightSample s) {
    return s.Li * bxdf.eval(wo, s.wi) * max(0, dot(s.wi, geom.normal));
}

struct DirectionalLight : ILightEnv {
    float3 direction;  // the direction light travels
    float3 intensity;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        LightSample s;
        s.Li = intensity;
        s.wi = -direction;
        return integrateSingleRay(bxdf, geom, wo, s);
    }
};

struct PointLight : ILightEnv {
    float3 position;
    float3 intensity;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        float3 delta = position - geom.position;
        float d = length(delta);
        LightSample s;
        s.Li = intensity / (d * d);  // inverse-square falloff
        s.wi = delta / d;
        return integrateSingleRay(bxdf, geom, wo, s);
    }
};
