// A loose ConstantBuffer<S>: a uniform-buffer slot of the loose parameters, S laid out std140.
struct S { float3 a; float b; float4 c; float2 d; };
ConstantBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a.x + gShape.b + gShape.c.w + gShape.d.y; }
