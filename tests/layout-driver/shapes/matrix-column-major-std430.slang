// column_major float2x3 in a storage buffer: 3 columns of float2, stride 8, 24 bytes.
struct S { column_major float2x3 m; float b; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape[id.x].m[0].x + gShape[id.x].m[1].z + gShape[id.x].b; }
