// The same nesting in a storage buffer: no rounding to 16, i at 4, y at 8.
struct Inner { float a; };
struct S { float x; Inner i; float y; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape[id.x].x + gShape[id.x].i.a + gShape[id.x].y; }
