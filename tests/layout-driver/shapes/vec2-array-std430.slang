// float2 arrays in a storage buffer: stride 8; the following float packs right after.
struct S { float2 a[3]; float b; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape[id.x].b;
    for (int i = 0; i < 3; ++i) sum += gShape[id.x].a[i].x + gShape[id.x].a[i].y;
    gOut[id.x] = sum;
}
