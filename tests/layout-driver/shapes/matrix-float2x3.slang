// float2x3 row-major: 2 rows of float3 (GLSL mat2x3), stride 16, 32 bytes.
struct S { float a; float2x3 m; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.a + gShape.b;
    for (int i = 0; i < 2; ++i) sum += gShape.m[i].x + gShape.m[i].y;
    gOut[id.x] = sum;
}
