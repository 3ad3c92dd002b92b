// A constant diffuse material: the simplest IMaterial.
module lambertian_material;

__exported import material;

// A diffuse surface of one color; no textures, no emission.
struct LambertianMaterial : IMaterial {
    float3 albedo;

    typedef Lambertian Pattern;

    SurfaceGeometry shadingGeometry(SurfaceGeometry geom) { return geom; }

    Lambertian evalPattern(SurfaceGeometry geom) {
        Lambertian b;
        b.albedo = albedo;
        return b;
    }

    float3 emission(SurfaceGeometry geom) { return float3(0.0, 0.0, 0.0); }
    float opacity(SurfaceGeometry geom) { return 1.0; }
};
