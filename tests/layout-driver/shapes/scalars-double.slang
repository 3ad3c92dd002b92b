// Doubles are 8-byte aligned; a float fits between two of them.
struct S { double a; float b; double c; float d; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = float(gShape.a) + gShape.b + float(gShape.c) + gShape.d; }
