// column_major float3x4: 4 columns of float3, 64 bytes (docs/layout.md).
struct S { float a; column_major float3x4 m; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.a + gShape.b;
    for (int i = 0; i < 3; ++i) sum += gShape.m[i].x + gShape.m[i].w;
    gOut[id.x] = sum;
}
