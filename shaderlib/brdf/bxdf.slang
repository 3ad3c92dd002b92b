// The reflectance models of the library: the surface a shader sees, the BxDF interface, and the BxDFs every
// material builds on. The math is in free functions so that the uber shader, which cannot be generic,
// evaluates exactly the same expressions as the generic designs.
module bxdf;

static const float kPi = 3.14159265;

// Roughness below this makes the GGX lobe a near-delta whose peak overflows at normal incidence.
static const float kMinAlpha = 0.002;
// Cosines are clamped to this so that 1 / (n.v) stays finite at grazing angles.
static const float kMinCosine = 0.0001;

// The interpolated surface at a shading point, in world space. `normal` is normalized; `tangent.w` is the
// bitangent's handedness (glTF: bitangent = cross(normal, tangent.xyz) * tangent.w).
struct SurfaceGeometry {
    float3 position;
    float3 normal;
    float2 uv;
    float4 tangent;
};

// A reflectance model. `evaluate` is f(wi, wo) * max(dot(n, wi), 0): a light multiplies it by its incident
// radiance. `ambient` is the reflectance under uniform unit white radiance (the directional albedo).
interface IBxDF {
    float3 evaluate(float3 wi, float3 wo, SurfaceGeometry geom);
    float3 ambient(float3 wo, SurfaceGeometry geom);
};

// The cosine n.wi, zero below the horizon.
float cosineIncident(float3 wi, SurfaceGeometry geom) {
    return saturate(dot(geom.normal, wi));
}

// The cosine n.wo, clamped away from zero so that visibility terms stay finite.
float cosineOutgoing(float3 wo, SurfaceGeometry geom) {
    return clamp(dot(geom.normal, wo), kMinCosine, 1.0);
}

// Normalizes v; the zero vector stays zero instead of becoming NaN (wi = -wo gives no half vector).
float3 safeNormalize(float3 v) {
    return v * rsqrt(max(dot(v, v), 1e-12));
}

// glTF's alpha = perceptual roughness squared, clamped away from the delta lobe.
float roughnessToAlpha(float roughness) {
    float r = saturate(roughness);
    return max(r * r, kMinAlpha);
}

// Trowbridge-Reitz (GGX) normal distribution D(h) for n.h and alpha.
float ggxDistribution(float nDotH, float alpha) {
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Smith's height-correlated masking-shadowing, folded with the 1 / (4 n.l n.v) of the microfacet BRDF:
// V = G2 / (4 n.l n.v) (Heitz 2014; the form glTF's appendix B gives).
float smithVisibility(float nDotL, float nDotV, float alpha) {
    float a2 = alpha * alpha;
    float ggxL = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
    float ggxV = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
    float denominator = ggxL + ggxV;
    return denominator > 0.0 ? 0.5 / denominator : 0.0;
}

// Schlick's Fresnel approximation for the reflectance f0 at normal incidence.
float3 schlickFresnel(float3 f0, float vDotH) {
    float m = saturate(1.0 - vDotH);
    float m2 = m * m;
    return f0 + (float3(1.0, 1.0, 1.0) - f0) * (m2 * m2 * m);
}

// The microfacet lobe's D * V for a light direction (no Fresnel, no cosine): shared by GgxSpecular and
// MetallicRoughness, so both clamp the same way.
float ggxLobe(float3 wi, float3 wo, SurfaceGeometry geom, float alpha) {
    float3 h = safeNormalize(wi + wo);
    float nDotL = cosineIncident(wi, geom);
    float nDotV = cosineOutgoing(wo, geom);
    float nDotH = saturate(dot(geom.normal, h));
    return ggxDistribution(nDotH, alpha) * smithVisibility(nDotL, nDotV, alpha);
}

// The half-vector cosine v.h that Fresnel takes.
float halfVectorCosine(float3 wi, float3 wo) {
    return saturate(dot(wo, safeNormalize(wi + wo)));
}

// The directional albedo of a GGX lobe with Schlick Fresnel, as a scale and bias of f0 (Karis' analytic fit
// of the split-sum table, "Physically Based Shading on Mobile", 2014): albedo ~= f0 * x + y.
float2 ggxAlbedoScaleBias(float roughness, float nDotV) {
    float4 c0 = float4(-1.0, -0.0275, -0.572, 0.022);
    float4 c1 = float4(1.0, 0.0425, 1.04, -0.04);
    float4 r = saturate(roughness) * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * nDotV)) * r.x + r.y;
    return float2(-1.04, 1.04) * a004 + r.zw;
}

// The hemispherical albedo of the GGX lobe with reflectance f0 for the view cosine.
float3 ggxAmbient(float3 f0, float roughness, float nDotV) {
    float2 ab = ggxAlbedoScaleBias(roughness, nDotV);
    return saturate(f0 * ab.x + float3(ab.y, ab.y, ab.y));
}

// A diffuse surface: f = albedo / pi.
struct Lambertian : IBxDF {
    float3 albedo;

    float3 evaluate(float3 wi, float3 wo, SurfaceGeometry geom) {
        return albedo * (cosineIncident(wi, geom) / kPi);
    }

    float3 ambient(float3 wo, SurfaceGeometry geom) {
        return albedo;
    }
};

// A GGX specular lobe alone: Fresnel from f0 at normal incidence, perceptual roughness (alpha = roughness^2).
struct GgxSpecular : IBxDF {
    float3 f0;
    float roughness;

    float3 evaluate(float3 wi, float3 wo, SurfaceGeometry geom) {
        float alpha = roughnessToAlpha(roughness);
        float3 fresnel = schlickFresnel(f0, halfVectorCosine(wi, wo));
        return fresnel * (ggxLobe(wi, wo, geom, alpha) * cosineIncident(wi, geom));
    }

    float3 ambient(float3 wo, SurfaceGeometry geom) {
        return ggxAmbient(f0, roughness, cosineOutgoing(wo, geom));
    }
};

// The diffuse color of the glTF metallic-roughness model: metals have none.
float3 metallicDiffuseColor(float3 baseColor, float metallic) {
    return lerp(baseColor, float3(0.0, 0.0, 0.0), saturate(metallic));
}

// The reflectance at normal incidence of the glTF model: 4% for dielectrics, the base color for metals.
float3 metallicF0(float3 baseColor, float metallic) {
    return lerp(float3(0.04, 0.04, 0.04), baseColor, saturate(metallic));
}

// glTF 2.0 metallic-roughness (spec appendix B): f = F * D * V + (1 - F) * c_diff / pi, with
// F = Schlick(f0 = mix(0.04, baseColor, metallic)) and c_diff = mix(baseColor, 0, metallic).
// `occlusion` scales the ambient term only (glTF's occlusion texture affects indirect light).
struct MetallicRoughness : IBxDF {
    float3 baseColor;
    float metallic;
    float roughness;
    float occlusion;

    float3 evaluate(float3 wi, float3 wo, SurfaceGeometry geom) {
        float alpha = roughnessToAlpha(roughness);
        float3 f0 = metallicF0(baseColor, metallic);
        float3 fresnel = schlickFresnel(f0, halfVectorCosine(wi, wo));
        float3 diffuse = (float3(1.0, 1.0, 1.0) - fresnel) * metallicDiffuseColor(baseColor, metallic) / kPi;
        float3 specular = fresnel * ggxLobe(wi, wo, geom, alpha);
        return (diffuse + specular) * cosineIncident(wi, geom);
    }

    float3 ambient(float3 wo, SurfaceGeometry geom) {
        float3 f0 = metallicF0(baseColor, metallic);
        float3 specular = ggxAmbient(f0, roughness, cosineOutgoing(wo, geom));
        float3 diffuse = (float3(1.0, 1.0, 1.0) - specular) * metallicDiffuseColor(baseColor, metallic);
        return (diffuse + specular) * occlusion;
    }
};

// A diffuse and a GGX lobe, summed (GlossyMaterial's pattern). The sum is plain, so the uber shader's two
// layers reproduce it exactly; keep diffuse.albedo + specular.f0 <= 1 for energy conservation.
struct GlossyBxDF : IBxDF {
    Lambertian diffuse;
    GgxSpecular specular;

    float3 evaluate(float3 wi, float3 wo, SurfaceGeometry geom) {
        return diffuse.evaluate(wi, wo, geom) + specular.evaluate(wi, wo, geom);
    }

    float3 ambient(float3 wo, SurfaceGeometry geom) {
        return diffuse.ambient(wo, geom) + specular.ambient(wo, geom);
    }
};
