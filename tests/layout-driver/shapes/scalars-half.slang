// half is 2 bytes in layout/ but GLSL 450 without extensions has no 16-bit float: the emitter refuses it.
//LAYOUT-DRIVER-UNSUPPORTED: half (16-bit floats)
struct S { half a; float b; half c; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = float(gShape.a) + gShape.b + float(gShape.c); }
