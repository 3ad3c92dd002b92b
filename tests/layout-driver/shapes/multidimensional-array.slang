// An array of arrays: the inner array's stride rounds to 16, the outer one is the inner array's size.
struct S { float a[2][3]; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.b;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) sum += gShape.a[i][j];
    gOut[id.x] = sum;
}
