// float2x2 row-major (default): 2 rows of float2, matrix stride 16 in std140.
struct S { float a; float2x2 m; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.a + gShape.b;
    for (int i = 0; i < 2; ++i) sum += gShape.m[i].x + gShape.m[i].y;
    gOut[id.x] = sum;
}
