// Signed and unsigned 32-bit integers interleaved.
struct S { int a; uint b; int c; uint d; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = float(gShape.a) + float(gShape.b) + float(gShape.c) + float(gShape.d); }
