// Five floats: std140 packs scalars at their own 4-byte alignment.
struct S { float a; float b; float c; float d; float e; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a + gShape.b + gShape.c + gShape.d + gShape.e; }
