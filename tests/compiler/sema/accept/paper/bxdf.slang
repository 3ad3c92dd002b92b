// The paper's listing 4 (and 5): what a surface point looks like to shading, the reflectance interface, and
// two BxDFs. Every other module of the paper's renderer builds on this one.
module bxdf;

static const float kPi = 3.14159265;

struct SurfaceGeometry {
    float3 position;
    float3 normal;
    float2 uv;
};

struct LightSample {
    float3 Li;  // incident radiance
    float3 wi;  // direction towards the light
};

// Listing 4: a reflectance function, evaluated for an outgoing and an incident direction.
interface IBxDF {
    float3 eval(float3 wo, float3 wi);
};

// Listing 5: a trivial diffuse BRDF.
struct Lambertian : IBxDF {
    float3 albedo;
    float3 eval(float3 wo, float3 wi) { return albedo / kPi; }
};

// A skeleton of the Disney principled BRDF: diffuse with Schlick's Fresnel retro-reflection and a GGX lobe.
struct DisneyBRDF : IBxDF {
    float3 baseColor;
    float roughness;
    float metallic;

    float schlickWeight(float cosTheta) {
        float m = saturate(1.0 - cosTheta);
        float m2 = m * m;
        return m2 * m2 * m;
    }

    float ggx(float nDotH) {
        float a2 = roughness * roughness * roughness * roughness;
        float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
        return a2 / (kPi * d * d);
    }

    float3 eval(float3 wo, float3 wi) {
        // Shading frame: the normal is +z.
        float3 h = normalize(wo + wi);
        float fd90 = 0.5 + 2.0 * roughness * dot(wi, h) * dot(wi, h);
        float fd = lerp(1.0, fd90, schlickWeight(wi.z)) * lerp(1.0, fd90, schlickWeight(wo.z));
        float3 diffuse = baseColor / kPi * fd * (1.0 - metallic);
        float3 f0 = lerp(float3(0.04, 0.04, 0.04), baseColor, metallic);
        float3 specular = f0 * ggx(saturate(h.z)) / max(4.0 * wi.z * wo.z, 1e-4);
        return diffuse + specular;
    }
};
