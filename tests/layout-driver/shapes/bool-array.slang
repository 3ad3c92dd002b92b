// An array of bool: 16-byte elements in std140.
struct S { bool flags[3]; float x; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.x;
    for (int i = 0; i < 3; ++i) sum += gShape.flags[i] ? 1.0 : 0.0;
    gOut[id.x] = sum;
}
