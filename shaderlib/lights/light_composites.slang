// Lighting environments built from others: each is an ILightEnv itself, so they nest
// (LightPair<DirectionalLight, LightArray<PointLight, 16>>) and a scene's lights are one type.
module light_composites;

__exported import lights;

// Up to N lights of one kind; the first `count` are live (a run-time count, a compile-time capacity).
struct LightArray<L : ILightEnv, let N : int> : ILightEnv {
    int count;
    L lights[N];

    // The loop runs to the compile-time N (unrolled) and weighs dead entries by 0, so every index into `lights`
    // is a constant and no branch depends on the block's `count` (docs/shaderlib.md, "Branches on block data").
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        float3 sum = float3(0.0, 0.0, 0.0);
        [unroll]
        for (int i = 0; i < N; i++) {
            sum += (i < count ? 1.0 : 0.0) * lights[i].illuminate(bxdf, geom, wo);
        }
        return sum;
    }
};

// Two environments of any kinds, summed.
struct LightPair<H : ILightEnv, T : ILightEnv> : ILightEnv {
    H head;
    T tail;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) {
        return head.illuminate(bxdf, geom, wo) + tail.illuminate(bxdf, geom, wo);
    }
};

// No light at all: the environment of a scene without lights (only emission shows). `unused` is there because
// the GLSL targets cannot yet read a struct without data out of a block; leave it 0.
struct NoLights : ILightEnv {
    int unused;

    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo) { return float3(0.0, 0.0, 0.0); }
};
