// The paper's LightArray<L, N>: a value parameter as the array size, instantiated with PointLight and 4.
interface ILight { float power(); };
struct PointLight : ILight {
    float3 position;
    float3 color;
    float power() { return position.x + color.y; }
};
struct LightArray<L : ILight, let N : int> : ILight {
    int count;
    L lights[N];
    float power() {
        float sum = float(count);
        for (int i = 0; i < N; ++i) sum += lights[i].power();
        return sum;
    }
};
ParameterBlock<LightArray<PointLight, 4> > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.power(); }
