// The paper's listing 7: lighting environments built from others. Each is itself an ILightEnv, so they nest
// (LightPair<DirectionalLight, LightArray<PointLight, 16>>).
module light_composites;

import lights;

// Up to N lights of one kind; `count` says how many are live.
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

// Two environments of any kinds, summed.
struct LightPair<T : ILightEnv, U : ILightEnv> : ILightEnv {
    T first;
    U second;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return first.illuminate(bxdf, geom, wo) + second.illuminate(bxdf, geom, wo);
    }
};

// The composites apply, check their bounds and substitute their members.
float3 shadeExample(LightPair<DirectionalLight, LightArray<PointLight, 16> > env, Lambertian bxdf, SurfaceGeometry g) {
    PointLight p = env.second.lights[3];
    return env.illuminate(bxdf, g, float3(0, 0, 1)) + p.intensity;
}
