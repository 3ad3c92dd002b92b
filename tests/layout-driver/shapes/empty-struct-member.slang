// Edge case: a struct with no data (methods only) as a member. layout/ gives it no bytes; the emitter writes
// GLSL structs with an `int empty;` stand-in, so the driver may disagree about what follows it.
struct Empty { float one() { return 1.0; } };
struct S { float a; Empty e; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a + gShape.e.one() + gShape.b; }
