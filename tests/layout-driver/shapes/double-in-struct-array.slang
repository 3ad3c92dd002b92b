// Doubles inside an array of structs: the struct aligns to 16 in std140, its size to 16.
struct D { double x; float y; };
struct S { D items[2]; float z; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.z;
    for (int i = 0; i < 2; ++i) sum += float(gShape.items[i].x) + gShape.items[i].y;
    gOut[id.x] = sum;
}
