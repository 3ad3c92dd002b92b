// Buffers: structured (read-only and read-write, with Load, indexing, GetDimensions), byte-address (Load,
// Load2..4, Store, Store2..4), typed RWTexture2D written by a compute shader, ConstantBuffer<T> and
// Buffer<T>.
struct Particle {
    float3 position;
    float life;
    float3 velocity;
    uint flags;
};

struct SimParams {
    float dt;
    float3 gravity;
    uint count;
};

StructuredBuffer<Particle> gParticlesIn;
RWStructuredBuffer<Particle> gParticlesOut;
ByteAddressBuffer gIndirectArgs;
RWByteAddressBuffer gCounters;
RWTexture2D<float4> gDensity;
RWTexture2D<float> gHeat;
ConstantBuffer<SimParams> gSim;
Buffer<float4> gForces;
RWBuffer<uint> gAlive;

[shader("compute")]
[numthreads(256, 1, 1)]
void simulate(uint3 id : SV_DispatchThreadID) {
    uint count, stride;
    gParticlesIn.GetDimensions(count, stride);
    if (id.x >= min(count, gSim.count)) return;
    Particle p = gParticlesIn[id.x];
    Particle same = gParticlesIn.Load(id.x);
    p.velocity += (gSim.gravity + gForces[id.x % 16].xyz) * gSim.dt;
    p.position += p.velocity * gSim.dt;
    p.life -= gSim.dt;
    gParticlesOut[id.x] = p;
    gParticlesOut[id.x].flags = same.flags | 1u;

    uint baseVertex = gIndirectArgs.Load(0);
    uint2 counts = gIndirectArgs.Load2(4);
    uint4 all = gIndirectArgs.Load4(16);
    uint3 three = gCounters.Load3(32);
    gCounters.Store(0, baseVertex + counts.x);
    gCounters.Store2(8, counts);
    gCounters.Store3(16, three);
    gCounters.Store4(32, all);
    uint slot;
    gCounters.InterlockedAdd(48, 1, slot);
    gAlive[slot] = id.x;

    uint w, h;
    gDensity.GetDimensions(w, h);
    uint2 cell = uint2(saturate(p.position.xy) * float2(w - 1, h - 1));
    gDensity[cell] = gDensity[cell] + float4(1, 1, 1, 1) * 0.01;
    gHeat[cell] = max(gHeat[cell], p.life);
}
