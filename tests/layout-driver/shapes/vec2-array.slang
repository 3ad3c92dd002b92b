// float2 arrays: stride 16 in std140 (8 in std430).
struct S { float2 a[3]; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.b;
    for (int i = 0; i < 3; ++i) sum += gShape.a[i].x + gShape.a[i].y;
    gOut[id.x] = sum;
}
