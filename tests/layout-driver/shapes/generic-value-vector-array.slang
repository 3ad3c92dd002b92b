// A value parameter sizing an array of vectors.
struct Ring<let N : int> { float2 points[N]; float scale; };
ParameterBlock<Ring<5> > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.scale;
    for (int i = 0; i < 5; ++i) sum += gShape.points[i].x * gShape.points[i].y;
    gOut[id.x] = sum;
}
