// float2 is 8-byte aligned: a scalar before it leaves a 4-byte hole.
struct S { float a; float2 b; float c; float2 d; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a + gShape.b.x + gShape.b.y + gShape.c + gShape.d.x + gShape.d.y; }
