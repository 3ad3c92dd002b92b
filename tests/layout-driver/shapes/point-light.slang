// A light as a C++ user writes it for std140: position then radius in one 16-byte row.
struct PointLight { float3 position; float radius; float3 color; float intensity; };
struct S { PointLight light; float3 ambient; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    PointLight l = gShape.light;
    gOut[id.x] = l.position.x + l.radius + l.color.y + l.intensity + gShape.ambient.z;
}
