// float4x4 row-major: 4 rows of float4, 64 bytes.
struct S { float a; float4x4 m; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.a + gShape.b;
    for (int i = 0; i < 4; ++i) sum += gShape.m[i].x + gShape.m[i].y;
    gOut[id.x] = sum;
}
