// The same four levels in a storage buffer.
struct A { float a; };
struct B { A a; float2 b; };
struct C { B b[2]; float c; };
struct S { float d; C c; float3 e; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    S s = gShape[id.x];
    float sum = s.d + s.c.c + s.e.y;
    for (int i = 0; i < 2; ++i) sum += s.c.b[i].a.a + s.c.b[i].b.y;
    gOut[id.x] = sum;
}
