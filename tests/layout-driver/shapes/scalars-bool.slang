// bool is a 32-bit value in a block on both APIs.
struct S { bool a; float b; bool c; int d; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = (gShape.a ? 1.0 : 0.0) + gShape.b + (gShape.c ? 2.0 : 0.0) + float(gShape.d); }
