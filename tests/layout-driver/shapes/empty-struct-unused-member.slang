// Edge case: a data-less struct member nothing reads. layout/ gives it no bytes (b at 4); GLSL has no empty
// structs (a stand-in member would take bytes), so the emitter refuses it in block data.
//LAYOUT-DRIVER-UNSUPPORTED: a struct without data
struct Empty { float one() { return 1.0; } };
struct S { float a; Empty e; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a + gShape.b; }
