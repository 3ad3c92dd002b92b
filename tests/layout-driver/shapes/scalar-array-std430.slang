// The same struct in a storage buffer: std430 stride 4, y at 16, element size 20.
struct S { float x[4]; float y; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    S s = gShape[id.x];
    float sum = s.y;
    for (int i = 0; i < 4; ++i) sum += s.x[i];
    gOut[id.x] = sum;
}
