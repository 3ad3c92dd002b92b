//FACETC-ARGS: -entry histogram -stage compute
// Compute: structured, byte-address and cbuffer parameters, groupshared memory, atomics with and without the
// original value, barriers, loops, continue, switch and float fmod.
RWStructuredBuffer<uint> counts;
StructuredBuffer<float4> inputs;
RWByteAddressBuffer raw;
cbuffer Params { uint count; float scale; };
groupshared uint tile[64];

float weight(float x) { return frac(x) * rsqrt(x + 1.0) + fmod(x, 3.0); }

[numthreads(64, 1, 1)]
void histogram(uint3 id : SV_DispatchThreadID, uint gi : SV_GroupIndex) {
    tile[gi] = 0;
    GroupMemoryBarrierWithGroupSync();
    if (id.x >= count) return;
    float4 v = inputs[id.x] * scale;
    uint bin = uint(saturate(v.x) * 63.0);
    uint old;
    InterlockedAdd(tile[bin], 1, old);
    GroupMemoryBarrierWithGroupSync();
    for (int i = 0; i < 4; ++i) {
        if (i == 2) continue;
        v.y += weight(float(i)) * lerp(v.z, v.w, 0.5);
    }
    switch (gi % 3) { case 0: v.x = 1; break; case 1: v.x = 2; break; default: break; }
    InterlockedAdd(counts[gi], tile[gi]);
    raw.Store(gi * 4, asuint(v.y));
}
