// A short scalar array then a float3: the array's std140 padding moves the float3.
struct S { float a[2]; float3 b; float c; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.a[0] + gShape.a[1] + gShape.b.y + gShape.c; }
