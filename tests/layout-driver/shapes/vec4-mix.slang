// float4 members between scalars and a trailing float3.
struct S { float4 a; float b; float4 c; float3 d; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a.w + gShape.b + gShape.c.x + gShape.d.z; }
