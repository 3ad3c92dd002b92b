// float3 array elements take 16 bytes each in std140.
struct S { float3 a[3]; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.b;
    for (int i = 0; i < 3; ++i) sum += gShape.a[i].x + gShape.a[i].z;
    gOut[id.x] = sum;
}
