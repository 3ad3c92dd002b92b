// LightPair<DirectionalLight, LightArray<PointLight, 2>>: generics nested with a value argument.
interface ILight { float power(); };
struct PointLight : ILight {
    float3 position;
    float radius;
    float power() { return position.y + radius; }
};
struct DirectionalLight : ILight {
    float3 direction;
    float power() { return direction.z; }
};
struct LightArray<L : ILight, let N : int> : ILight {
    L lights[N];
    float power() {
        float sum = 0;
        for (int i = 0; i < N; ++i) sum += lights[i].power();
        return sum;
    }
};
struct LightPair<T : ILight, U : ILight> : ILight {
    T first;
    U second;
    float power() { return first.power() + second.power(); }
};
ParameterBlock<LightPair<DirectionalLight, LightArray<PointLight, 2> > > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.power(); }
