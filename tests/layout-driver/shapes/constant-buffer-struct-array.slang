// A ConstantBuffer whose element holds an array of structs and a matrix.
struct Light { float3 position; float radius; };
struct S { float4x4 viewProj; Light lights[2]; float exposure; };
ConstantBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.exposure + gShape.viewProj[3].w;
    for (int i = 0; i < 2; ++i) sum += gShape.lights[i].position.x + gShape.lights[i].radius;
    gOut[id.x] = sum;
}
