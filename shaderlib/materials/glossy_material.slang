// A constant glossy material: a diffuse lobe plus a GGX lobe with its own f0 (plastics, varnish), so a scene
// has a material kind besides the metallic-roughness one.
module glossy_material;

__exported import material;

// pattern = GlossyBxDF { Lambertian(diffuse), GgxSpecular(f0, roughness) }.
struct GlossyMaterial : IMaterial {
    float3 f0;
    float roughness;
    float3 diffuse;

    typedef GlossyBxDF Pattern;

    SurfaceGeometry shadingGeometry(SurfaceGeometry geom) { return geom; }

    GlossyBxDF evalPattern(SurfaceGeometry geom) {
        GlossyBxDF b;
        b.diffuse.albedo = diffuse;
        b.specular.f0 = f0;
        b.specular.roughness = roughness;
        return b;
    }

    float3 emission(SurfaceGeometry geom) { return float3(0.0, 0.0, 0.0); }
    float opacity(SurfaceGeometry geom) { return 1.0; }
};
