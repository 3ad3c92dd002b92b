// An array of structs: each element is rounded to 16 in std140; the count after it.
struct Light { float3 position; float radius; };
struct S { Light lights[3]; int count; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = float(gShape.count);
    for (int i = 0; i < 3; ++i) sum += gShape.lights[i].position.y + gShape.lights[i].radius;
    gOut[id.x] = sum;
}
