// Two parameter blocks in one program, each with its own uniform buffer (Vulkan set, GL binding).
struct Camera { float4x4 viewProj; float3 position; };
struct Material { float4 albedo; float roughness; float2 uvScale; };
ParameterBlock<Camera> gCamera;
ParameterBlock<Material> gMaterial;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gCamera.viewProj[0].x + gCamera.position.z + gMaterial.albedo.w + gMaterial.roughness + gMaterial.uvScale.y;
}
