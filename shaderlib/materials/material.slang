// What a material is to the forward pass: it may bend the shading normal, it produces the BxDF of a surface
// point (pattern generation, the BxDF being an associated type), and it may emit light. Helpers shared by
// the materials and by the uber shader live here too, so every design runs the same code.
module material;

__exported import bxdf;

// A surface description. The forward pass asks opacity first (a pixel of opacity 0 is discarded), then calls
// shadingGeometry (normal mapping; identity for most), evalPattern on its result, and adds emission once.
interface IMaterial {
    associatedtype Pattern : IBxDF;
    SurfaceGeometry shadingGeometry(SurfaceGeometry geom);
    Pattern evalPattern(SurfaceGeometry geom);
    float3 emission(SurfaceGeometry geom);
    // 1 for an opaque surface; 0 or 1 under an alpha test; the blend weight of a blended one (glTF alphaMode).
    float opacity(SurfaceGeometry geom);
};

// Replaces the normal by a tangent-space normal-map sample (texel in [0, 1], glTF convention: +y up in
// texture space); normalScale scales its x and y (glTF normalTexture.scale). A degenerate tangent keeps the
// interpolated normal rather than producing NaN.
SurfaceGeometry perturbNormal(SurfaceGeometry geom, float3 texel, float normalScale) {
    float3 t = texel * 2.0 - float3(1.0, 1.0, 1.0);
    t = float3(t.x * normalScale, t.y * normalScale, t.z);
    float3 n = geom.normal;
    float3 tangent = geom.tangent.xyz - n * dot(n, geom.tangent.xyz);
    if (dot(tangent, tangent) < 1e-12)
        return geom;
    tangent = normalize(tangent);
    float3 bitangent = cross(n, tangent) * (geom.tangent.w < 0.0 ? -1.0 : 1.0);
    SurfaceGeometry result = geom;
    result.normal = safeNormalize(tangent * t.x + bitangent * t.y + n * t.z);
    if (dot(result.normal, result.normal) < 0.5)
        result.normal = n;
    return result;
}

// glTF occlusion: 1 + strength * (texel.r - 1).
float occlusionFromTexel(float texel, float occlusionStrength) {
    return 1.0 + occlusionStrength * (texel - 1.0);
}
