// An array of structs ending in a scalar, then a float2.
struct T { float3 v; float a; };
struct S { T t[2]; float2 z; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.z.x + gShape.z.y;
    for (int i = 0; i < 2; ++i) sum += gShape.t[i].v.x + gShape.t[i].a;
    gOut[id.x] = sum;
}
