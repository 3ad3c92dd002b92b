// std430: a struct ending in a float3 is 16-aligned (the float3's alignment), so b still starts at 32.
struct Tail { float a; float3 v; };
struct S { Tail t; float b; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape[id.x].t.a + gShape[id.x].t.v.z + gShape[id.x].b; }
