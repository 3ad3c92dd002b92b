//FACETC-ARGS: -entry forwardPass -stage fragment -specialize TexturedLambertian,LightPair<DirectionalLight,LightArray<PointLight,3>>
// (Named forward-shading, not forward-pass: `import forward_pass;` in paper-forward-pass.slang looks here first and, by
// Slang's file-name rule, would find a forward-pass.slang before the -I folder's forward_pass.slang.)
// The paper's forward pass specialized: M.Pattern becomes Lambertian, every witness call a direct call,
// N folds to 3, and each specialized function appears once (PointLight's illuminate is shared).
struct Geometry { float3 position; float3 normal; float2 uv; };

interface IBxDF { float3 eval(float3 wo, float3 wi); };
interface IMaterial {
    associatedtype Pattern : IBxDF;
    Pattern evalPattern(Geometry g);
};
interface ILightEnv { float3 illuminate<B : IBxDF>(B bxdf, Geometry g, float3 wo); };

struct Lambertian : IBxDF {
    float3 albedo;
    float3 eval(float3 wo, float3 wi) { return albedo / 3.14159265; }
};

struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    SamplerState sampler;
    typedef Lambertian Pattern;
    Lambertian evalPattern(Geometry g) {
        Lambertian b;
        b.albedo = albedoMap.Sample(sampler, g.uv).rgb;
        return b;
    }
};

struct DirectionalLight : ILightEnv {
    float3 direction;
    float3 color;
    float3 illuminate<B : IBxDF>(B bxdf, Geometry g, float3 wo) {
        return color * bxdf.eval(wo, -direction) * saturate(dot(-direction, g.normal));
    }
};

struct PointLight : ILightEnv {
    float3 position;
    float3 color;
    float3 illuminate<B : IBxDF>(B bxdf, Geometry g, float3 wo) {
        float3 d = position - g.position;
        float3 wi = normalize(d);
        return color * bxdf.eval(wo, wi) * saturate(dot(wi, g.normal)) / dot(d, d);
    }
};

struct LightArray<L : ILightEnv, let N : int> : ILightEnv {
    L lights[N];
    float3 illuminate<B : IBxDF>(B bxdf, Geometry g, float3 wo) {
        float3 sum = 0;
        for (int i = 0; i < N; i++) sum += lights[i].illuminate(bxdf, g, wo);
        return sum;
    }
};

struct LightPair<H : ILightEnv, T : ILightEnv> : ILightEnv {
    H head;
    T tail;
    float3 illuminate<B : IBxDF>(B bxdf, Geometry g, float3 wo) {
        return head.illuminate(bxdf, g, wo) + tail.illuminate(bxdf, g, wo);
    }
};

struct Camera { float4x4 viewProj; float3 position; };
ParameterBlock<Camera> gCamera;

[shader("fragment")]
float4 forwardPass<M : IMaterial, L : ILightEnv>(ParameterBlock<M> material, ParameterBlock<L> lights, Geometry g) : SV_Target {
    float3 wo = normalize(gCamera.position - g.position);
    M.Pattern pattern = material.evalPattern(g);
    return float4(lights.illuminate(pattern, g, wo), 1);
}
