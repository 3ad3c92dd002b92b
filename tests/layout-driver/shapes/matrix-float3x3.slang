// float3x3 row-major: 3 rows of float3, stride 16, 48 bytes.
struct S { float a; float3x3 m; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.a + gShape.b;
    for (int i = 0; i < 3; ++i) sum += gShape.m[i].x + gShape.m[i].y;
    gOut[id.x] = sum;
}
