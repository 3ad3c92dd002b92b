// A struct holding a double3 is 32-aligned even in std140, so an array of it has stride 32.
struct DV { double3 b; float e; };
struct S { DV items[2]; float z; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.z;
    for (int i = 0; i < 2; ++i) sum += float(gShape.items[i].b.z) + gShape.items[i].e;
    gOut[id.x] = sum;
}
