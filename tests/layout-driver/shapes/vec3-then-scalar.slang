// docs/layout.md's example: a float fits after a float3, another float3 does not.
struct S { float3 a; float b; float3 c; float2 d; float3 e; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = dot(gShape.a, gShape.c) + gShape.b + gShape.d.x + gShape.d.y + gShape.e.z; }
