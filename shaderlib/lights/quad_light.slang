// Quad (polygonal area) lights, added to the library by this one file alone: no other module names them.
// The light extends IBxDF with a requirement (IAcceptQuadLight), so generic code bounded by IBxDF can hand
// any BxDF a quad light, and supplies that requirement for each BxDF in its own extension, evaluated in
// closed form:
// - Lambertian: the exact cosine integral of the polygon (Lambert's edge formula), after clipping the
//   polygon to the upper hemisphere of the normal, so quads crossing the horizon stay exact.
// - GGX (and the specular lobe of the metallic-roughness mix): linearly transformed cosines (Heitz, Dupuy,
//   Hill and Neubelt 2016). The polygon is transformed by M^-1(roughness, view angle), clipped and
//   integrated with the same edge formula; the result is scaled by the fitted magnitude and Fresnel terms.
//   The matrices come from shaderlib/tools/fit_ltc.cpp, which writes them as the module
//   quad_light_ltc_table.slang beside this file (docs/quad-light.md gives the fitting method and its error).
module quad_light;

import bxdf;
import lights;
import quad_light_ltc_table;

struct QuadLight;

// A BxDF that can integrate itself over a quad light (the quad light's requirement on every BxDF).
interface IAcceptQuadLight {
    // Outgoing radiance towards wo from the light's whole area: the integral of f * cos * radiance.
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo);
};

// Every BxDF must now accept quad lights; generic code bounded by IBxDF may call acceptQuadLight.
extension IBxDF : IAcceptQuadLight {}

// A one-sided quad emitting uniform radiance color * intensity (nits) towards
// cross(corners[1] - corners[0], corners[3] - corners[0]); the corners go round the quad in order.
struct QuadLight : ILightEnv {
    float3 corners[4];
    float3 color;
    float intensity;

    // The light's contribution to the BxDF at geom: the BxDF integrates itself over the quad.
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return bxdf.acceptQuadLight(this, geom, wo);
    }
};

// ---------------------------------------------------------------------------------------------------------
// Polygon integration

// Lambert's edge term for the arc from a to b: the angle between them times the unit normal of their plane
// (its z component is the edge's share of the cosine integral; the whole vector sums to the polygon's vector
// form factor). atan2 of |a x b| and a . b keeps the angle accurate near 0 and pi, where acos loses it; a and
// b are normalized so the degenerate-edge threshold is scale free.
float3 quadEdgeIntegral(float3 a, float3 b) {
    float3 ua = normalize(a);
    float3 ub = normalize(b);
    float3 c = cross(ua, ub);
    float s = length(c);
    if (s < 1e-7) return float3(0, 0, 0);  // a repeated vertex (clipping makes them): no arc, no contribution
    return c * (atan2(s, dot(ua, ub)) / s);
}

// The vector form factor of the quad v (vertices relative to the shading point, z along the normal) clipped
// to z >= 0: its z is the integral of max(cos theta, 0) / pi over the quad, in [0, 1], positive when the
// emitting side faces the point; its direction is the mean incident direction. Clipping is Sutherland-Hodgman
// (at most 8 vertices, even for a non-convex quad), then Lambert's formula sums the edges.
float3 quadClippedVectorIntegral(float3 v[4]) {
    float3 clipped[8];
    int count = 0;
    for (int i = 0; i < 4; i++) {
        float3 a = v[i];
        float3 b = v[(i + 1) & 3];
        if (a.z >= 0.0) {
            clipped[count] = a;
            count++;
        }
        if ((a.z >= 0.0) != (b.z >= 0.0)) {
            clipped[count] = lerp(a, b, a.z / (a.z - b.z));
            count++;
        }
    }
    float3 sum = float3(0, 0, 0);
    for (int j = 0; j < count; j++) {
        int next = j + 1 < count ? j + 1 : 0;
        sum += quadEdgeIntegral(clipped[next], clipped[j]);  // reversed: the emitting side counts positive
    }
    return sum / (2.0 * kPi);
}

// Whether the shading point is on the emitting side of the quad's plane.
bool quadFacesPoint(float3 corners[4], float3 position) {
    float3 lightNormal = cross(corners[1] - corners[0], corners[3] - corners[0]);
    return dot(position - corners[0], lightNormal) > 0.0;
}

// A right-handed frame (t1, t2, n) around the normal, t1 towards wo's tangential part (the LTC tables are
// fitted with the view direction in the x-z plane); any tangent when wo is along n (or zero).
float3x3 quadShadingFrame(float3 n, float3 wo) {
    float3 t = wo - n * dot(n, wo);
    if (dot(t, t) < 1e-10) t = abs(n.x) < 0.9 ? cross(n, float3(1, 0, 0)) : cross(n, float3(0, 1, 0));
    float3 t1 = normalize(t);
    float3 t2 = cross(n, t1);
    return float3x3(t1, t2, n);  // rows: mul(frame, d) gives d's coordinates in the frame
}

// The quad's corners relative to the shading point, in the frame.
void quadLocalCorners(float3 corners[4], float3 position, float3x3 frame, out float3 local[4]) {
    for (int i = 0; i < 4; i++) local[i] = mul(frame, corners[i] - position);
}

// The quad's vector form factor at geom in world space (see quadClippedVectorIntegral); zero from behind.
// dot(result, n) is the exact integral of max(cos, 0) / pi over the quad; its direction the mean incidence.
float3 quadVectorFormFactor(float3 corners[4], SurfaceGeometry geom) {
    if (!quadFacesPoint(corners, geom.position)) return float3(0, 0, 0);
    float3x3 frame = quadShadingFrame(geom.normal, float3(0, 0, 0));
    float3 local[4];
    quadLocalCorners(corners, geom.position, frame, local);
    float3 f = quadClippedVectorIntegral(local);
    if (f.z <= 0.0) return float3(0, 0, 0);
    return mul(f, frame);  // back to world space: f.x * t1 + f.y * t2 + f.z * n
}

// The exact integral of max(cos theta, 0) / pi over the quad at geom, in [0, 1] (the form factor):
// a Lambertian surface of albedo rho lit by radiance L from the quad reflects rho * L * this.
float quadFormFactor(float3 corners[4], SurfaceGeometry geom) {
    return max(dot(quadVectorFormFactor(corners, geom), geom.normal), 0.0);
}

// ---------------------------------------------------------------------------------------------------------
// LTC lookups: the tables (kLtcInverse, kLtcMagnitude) and their interpolation ltcBilinear are the generated
// module quad_light_ltc_table, which says what they hold.

// The table entry at (roughness, view cosine), bilinearly interpolated (both clamped to the fitted range).
void ltcLookup(float roughness, float cosTheta, out float4 inverse, out float4 magnitude) {
    float last = float(kLtcSize - 1);
    float x = saturate((roughness - kLtcMinRoughness) / (1.0 - kLtcMinRoughness)) * last;
    float y = sqrt(saturate(1.0 - max(cosTheta, kLtcMinCosine))) * last;
    ltcBilinear(x, y, inverse, magnitude);
}

// The integral over the quad of the normalized LTC lobe fitted to GGX at (roughness, view), in [0, 1], and
// the lobe's magnitude terms (A, B). A view below the horizon uses the grazing fit, as bxdf.slang clamps n.v.
float quadLtcGgxIntegral(float3 corners[4], SurfaceGeometry geom, float3 wo, float roughness,
                         out float2 magnitude) {
    magnitude = float2(0, 0);
    if (!quadFacesPoint(corners, geom.position)) return 0.0;
    float4 inverse;
    float4 mag;
    ltcLookup(roughness, dot(geom.normal, wo), inverse, mag);
    magnitude = mag.xy;
    float3x3 frame = quadShadingFrame(geom.normal, wo);
    float3 local[4];
    quadLocalCorners(corners, geom.position, frame, local);
    float3 transformed[4];
    for (int i = 0; i < 4; i++) {
        float3 v = local[i];
        transformed[i] = float3(inverse.x * v.x + inverse.y * v.z, v.y, inverse.z * v.x + inverse.w * v.z);
    }
    return max(quadClippedVectorIntegral(transformed).z, 0.0);
}

// ---------------------------------------------------------------------------------------------------------
// Free functions: the uber and preprocessor designs call these for their quad case, so every design
// computes the same thing.

// A Lambertian surface of the albedo lit by a quad of uniform radiance: exact (horizon clipping included).
float3 quadLightLambertian(float3 corners[4], float3 radiance, SurfaceGeometry geom, float3 albedo) {
    return albedo * radiance * quadFormFactor(corners, geom);
}

// The GGX lobe of bxdf.slang (Schlick Fresnel from f0, Smith height-correlated masking) lit by a quad,
// through the LTC fit: radiance * (integral of the fitted lobe over the quad) * (f0 * A + B).
float3 quadLightGgx(float3 corners[4], float3 radiance, SurfaceGeometry geom, float3 wo, GgxSpecular bxdf) {
    float2 magnitude;
    float integral = quadLtcGgxIntegral(corners, geom, wo, bxdf.roughness, magnitude);
    return radiance * integral * (bxdf.f0 * magnitude.x + float3(magnitude.y, magnitude.y, magnitude.y));
}

// The glTF metallic-roughness BRDF lit by a quad: the specular part through the LTC; the diffuse part's
// cosine integral exact, its (1 - F) weight taken at the quad's mean incident direction (the direction of
// the vector form factor), exact for small quads (docs/quad-light.md gives the error for large ones).
float3 quadLightMetallicRoughness(float3 corners[4], float3 radiance, SurfaceGeometry geom, float3 wo,
                                  MetallicRoughness bxdf) {
    GgxSpecular specular;
    specular.f0 = metallicF0(bxdf.baseColor, bxdf.metallic);
    specular.roughness = bxdf.roughness;
    float3 formFactor = quadVectorFormFactor(corners, geom);
    float3 meanIncident = safeNormalize(formFactor);
    float3 fresnel = schlickFresnel(specular.f0, halfVectorCosine(meanIncident, wo));
    float3 diffuse = (float3(1.0, 1.0, 1.0) - fresnel) * metallicDiffuseColor(bxdf.baseColor, bxdf.metallic);
    float cosineIntegral = max(dot(formFactor, geom.normal), 0.0);
    return diffuse * radiance * cosineIntegral + quadLightGgx(corners, radiance, geom, wo, specular);
}

// ---------------------------------------------------------------------------------------------------------
// The requirement, one extension per BxDF of bxdf.slang.

extension Lambertian : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return quadLightLambertian(light.corners, light.color * light.intensity, geom, albedo);
    }
};

extension GgxSpecular : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return quadLightGgx(light.corners, light.color * light.intensity, geom, wo, this);
    }
};

extension MetallicRoughness : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return quadLightMetallicRoughness(light.corners, light.color * light.intensity, geom, wo, this);
    }
};

// The diffuse-plus-GGX sum: each lobe integrates itself.
extension GlossyBxDF : IAcceptQuadLight {
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo) {
        return diffuse.acceptQuadLight(light, geom, wo) + specular.acceptQuadLight(light, geom, wo);
    }
};
