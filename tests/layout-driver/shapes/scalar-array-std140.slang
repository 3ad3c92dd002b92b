// docs/layout.md: float x[4] has stride 16 in std140, so y is at 64.
struct S { float x[4]; float y; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.y;
    for (int i = 0; i < 4; ++i) sum += gShape.x[i];
    gOut[id.x] = sum;
}
