// Edge case: a struct with no data (methods only) as a member. layout/ gives it no bytes; the emitter writes
// GLSL has no empty structs (a stand-in member would take bytes), so the emitter refuses it in block data.
//LAYOUT-DRIVER-UNSUPPORTED: a struct without data
struct Empty { float one() { return 1.0; } };
struct S { float a; Empty e; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a + gShape.e.one() + gShape.b; }
