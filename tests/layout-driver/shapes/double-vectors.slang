// double vectors: a double3 is 24 bytes aligned to 32.
struct S { double2 a; double3 b; double c; double4 d; float e; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = float(gShape.a.y + gShape.b.z + gShape.c + gShape.d.w) + gShape.e;
}
