//REFLECT-ENTRY: computeMain compute
// Loose parameters of every resource class a compute kernel uses: they form the implicit $Globals block
// (Vulkan set 0; GL ranges from 0), with the cbuffer's and the loose uniform's data in its uniform buffer.
struct Particle {
    float3 position;
    float mass;
    float2 velocity;
};

cbuffer Params {
    float deltaTime;
    uint count;
    float3 gravity;
};

ConstantBuffer<Particle> gReference;
StructuredBuffer<Particle> particlesIn;
RWStructuredBuffer<Particle> particlesOut;
RWByteAddressBuffer counters;
RWTexture2D<float4> heatMap;
uniform float4 tint;

groupshared float sharedMass[64];

[numthreads(64, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID, uint3 local : SV_GroupThreadID) {
    Particle p = particlesIn[id.x];
    sharedMass[local.x] = p.mass;
    GroupMemoryBarrierWithGroupSync();
    p.velocity += gravity.xy * deltaTime + gReference.velocity;
    p.position += float3(p.velocity, 0) * deltaTime;
    if (id.x < count) particlesOut[id.x] = p;
    uint previous;
    counters.InterlockedAdd(0, 1, previous);
    heatMap[uint2(id.x % 8, id.x / 8)] = tint * sharedMass[local.x];
}
