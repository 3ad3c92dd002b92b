// The seed paper's listings 3 to 8 as one complete module: IBxDF, IMaterial with its associated Pattern,
// Lambertian, TexturedLambertian, a DisneyBRDF skeleton, ILightEnv, DirectionalLight, PointLight, LightArray,
// LightPair, QuadLight with the IAcceptQuadLight extensions, and the generic forwardPass entry point.

struct SurfaceGeometry {
    float3 position;
    float3 normal;
    float2 uv;
};

struct LightSample {
    float3 Li;
    float3 wi;
};

// Listing 4: a reflectance function.
interface IBxDF {
    float3 eval(float3 wo, float3 wi);
};

// Listing 4: a material, whose pattern generation yields a BxDF.
interface IMaterial {
    associatedtype Pattern : IBxDF;
    Pattern evalPattern(SurfaceGeometry geom);
};

// Listing 5: a trivial diffuse BRDF and a textured material producing it.
struct Lambertian : IBxDF {
    float3 albedo;
    float3 eval(float3 wo, float3 wi) { return albedo; }
};

struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    SamplerState sampler;
    typedef Lambertian Pattern;
    Lambertian evalPattern(SurfaceGeometry geom) {
        Lambertian b;
        b.albedo = albedoMap.Sample(sampler, geom.uv).rgb;
        return b;
    }
};

struct DisneyBRDF : IBxDF {
    float3 baseColor;
    float roughness;
    float metallic;
    float3 eval(float3 wo, float3 wi) { return baseColor * (1.0 - metallic) / 3.14159; }
};

// Listing 6: lights.
interface ILightEnv {
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo);
};

float3 integrateSingleRay<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo, LightSample s) {
    return s.Li * bxdf.eval(wo, s.wi) * max(0, dot(s.wi, geom.normal));
}

struct DirectionalLight : ILightEnv {
    float3 direction;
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
        s.Li = intensity / (d * d);
        s.wi = delta / d;
        return integrateSingleRay(bxdf, geom, wo, s);
    }
};

// Listing 7: composite lighting environments.
struct LightArray<L : ILightEnv, let N : int> : ILightEnv {
    int count;
    L lights[N];
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        float3 sum = 0;
        for (int i = 0; i < count; i++)
            sum += lights[i].illuminate(bxdf, geom, wo);
        return sum;
    }
};

struct LightPair<T : ILightEnv, U : ILightEnv> : ILightEnv {
    T first;
    U second;
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return first.illuminate(bxdf, geom, wo) + second.illuminate(bxdf, geom, wo);
    }
};

// Listing 8: an area light whose integration depends on the BxDF.
struct QuadLight;

interface IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo);
};

extension IBxDF : IAcceptQuadLight {}

struct QuadLight : ILightEnv {
    float3 vertices[4];
    float3 intensity;
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return bxdf.acceptQuadLight(this, geom, wo);
    }
};

float3 LTC_Evaluate(QuadLight light, SurfaceGeometry geom, float3 wo, float3x3 transform) {
    return light.intensity * dot(geom.normal, wo) * transform[0];
}

extension Lambertian : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return albedo * LTC_Evaluate(light, geom, wo, float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1));
    }
};

extension DisneyBRDF : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return baseColor * LTC_Evaluate(light, geom, wo, float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1));
    }
};

// Listing 3: the entry point, generic in its material and lighting environment.
struct Camera {
    float4x4 viewProj;
    float3 position;
};

ParameterBlock<Camera> gCamera;

[shader("fragment")]
float4 forwardPass<M : IMaterial, L : ILightEnv>(
    uniform ParameterBlock<M> material,
    uniform ParameterBlock<L> lights,
    SurfaceGeometry geom) : SV_Target
{
    float3 wo = normalize(gCamera.position - geom.position);
    M.Pattern pattern = material.evalPattern(geom);
    float3 color = lights.illuminate(pattern, geom, wo);
    return float4(color, 1);
}

// A use of the composites: the types apply, check their bounds, and their members substitute.
float3 shadeExample(LightPair<DirectionalLight, LightArray<PointLight, 16> > env, Lambertian bxdf, SurfaceGeometry g) {
    PointLight p = env.second.lights[3];
    return env.illuminate(bxdf, g, float3(0, 0, 1)) + p.intensity;
}
