// The paper's light composites: LightArray<L, N> (a generic value parameter as the array size) and
// LightPair<T, U>, both lights themselves, nested, with a generic method over the BxDF.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

interface IBxDF {
    float eval(float cosine);
};
interface ILightEnv {
    float illuminate<B : IBxDF>(B bxdf, float position);
};

struct Lambert : IBxDF {
    float albedo;
    float eval(float cosine) { return albedo * cosine; }
};

struct PointLight : ILightEnv {
    float position;
    float intensity;
    float illuminate<B : IBxDF>(B bxdf, float p) {
        float d = abs(p - position);
        return bxdf.eval(1.0) * intensity / (1.0 + d);
    }
};

struct DirectionalLight : ILightEnv {
    float intensity;
    float illuminate<B : IBxDF>(B bxdf, float p) { return bxdf.eval(0.5) * intensity; }
};

struct LightArray<L : ILightEnv, let N : int> : ILightEnv {
    int count;
    L lights[N];
    float illuminate<B : IBxDF>(B bxdf, float p) {
        float sum = 0;
        for (int i = 0; i < count; i++) sum += lights[i].illuminate(bxdf, p);
        return sum;
    }
};

struct LightPair<T : ILightEnv, U : ILightEnv> : ILightEnv {
    T first;
    U second;
    float illuminate<B : IBxDF>(B bxdf, float p) {
        return first.illuminate(bxdf, p) + second.illuminate(bxdf, p);
    }
};

float shade<E : ILightEnv>(E env, float albedo, float p) {
    Lambert l = { albedo };
    return env.illuminate(l, p);
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    LightPair<DirectionalLight, LightArray<PointLight, 4> > env;
    env.first.intensity = 2.0;
    env.second.count = 3;
    for (int i = 0; i < 4; ++i) {
        env.second.lights[i].position = float(i);
        env.second.lights[i].intensity = 6.0;
    }
    outputBuffer[0] = shade(env, 0.5, 1.0);
    outputBuffer[1] = shade(env.first, 1.0, 0.0);
    outputBuffer[2] = shade(env.second, 1.0, 3.0);
    LightArray<DirectionalLight, 2> pair;
    pair.count = 2;
    pair.lights[0].intensity = 1.0;
    pair.lights[1].intensity = 3.0;
    outputBuffer[3] = shade(pair, 2.0, 0.0);
}
