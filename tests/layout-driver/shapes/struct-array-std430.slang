// An array of structs in a storage buffer: element stride is the struct size rounded to its alignment.
struct Item { float3 v; };
struct S { Item items[2]; float a; float2 b; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    S s = gShape[id.x];
    gOut[id.x] = s.items[0].v.x + s.items[1].v.z + s.a + s.b.y;
}
