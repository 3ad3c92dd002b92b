// A block whose type is an entry point's generic argument, specialized by the test (LAYOUT-DRIVER-ARGS).
//LAYOUT-DRIVER-ARGS: LightArray<PointLight, 3>
interface ILight { float power(); };
struct PointLight : ILight {
    float3 position;
    float radius;
    float power() { return position.x + radius; }
};
struct LightArray<L : ILight, let N : int> : ILight {
    L lights[N];
    float2 falloff;
    float power() {
        float sum = falloff.x + falloff.y;
        for (int i = 0; i < N; ++i) sum += lights[i].power();
        return sum;
    }
};
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain<E : ILight>(uint3 id : SV_DispatchThreadID, uniform ParameterBlock<E> lights) { gOut[id.x] = lights.power(); }
