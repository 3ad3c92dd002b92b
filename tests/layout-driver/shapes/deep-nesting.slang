// Four levels of structs with an array of structs in the middle.
struct A { float a; };
struct B { A a; float2 b; };
struct C { B b[2]; float c; };
struct S { float d; C c; float3 e; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.d + gShape.c.c + gShape.e.y;
    for (int i = 0; i < 2; ++i) sum += gShape.c.b[i].a.a + gShape.c.b[i].b.y;
    gOut[id.x] = sum;
}
