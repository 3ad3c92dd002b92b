// Arrays of matrices: each element keeps the matrix stride; the array stride is the matrix size.
struct S { float3x3 normals[2]; float2x2 uv[3]; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.b;
    for (int i = 0; i < 2; ++i) sum += gShape.normals[i][0].x + gShape.normals[i][2].z;
    for (int j = 0; j < 3; ++j) sum += gShape.uv[j][1].y;
    gOut[id.x] = sum;
}
