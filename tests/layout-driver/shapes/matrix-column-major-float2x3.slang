// column_major float2x3: 3 columns of float2, stride 16, 48 bytes in std140.
struct S { column_major float2x3 m; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.m[0].x + gShape.m[1].z + gShape.b; }
