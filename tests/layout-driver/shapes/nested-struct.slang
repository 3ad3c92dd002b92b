// docs/layout.md: a struct member is 16-aligned in std140 and the member after it starts at a multiple of 16.
struct Inner { float a; };
struct S { float x; Inner i; float y; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.x + gShape.i.a + gShape.y; }
