// A struct ending in a float3: its size rounds to 16, so the next member cannot use the float3's tail.
struct Tail { float a; float3 v; };
struct S { Tail t; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.t.a + gShape.t.v.z + gShape.b; }
