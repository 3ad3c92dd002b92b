// A float3 after a scalar moves to the next 16-byte boundary.
struct S { float a; float3 b; float c; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a + gShape.b.y + gShape.c; }
