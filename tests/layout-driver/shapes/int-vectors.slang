// Integer vectors of every width, signed and unsigned.
struct S { int2 a; uint3 b; int c; uint4 d; int3 e; uint f; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = float(gShape.a.y) + float(gShape.b.z) + float(gShape.c) + float(gShape.d.w) + float(gShape.e.x) + float(gShape.f);
}
