// bool vectors: 32-bit components like int vectors.
struct S { bool2 a; bool3 b; bool c; bool4 d; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = (gShape.a.y ? 1.0 : 0.0) + (gShape.b.z ? 2.0 : 0.0) + (gShape.c ? 4.0 : 0.0) + (gShape.d.w ? 8.0 : 0.0);
}
