#version 450 core
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

layout(std140, binding = 0) uniform Params {
    layout(offset = 0) uint count;
    layout(offset = 4) float scale;
};
layout(std430, binding = 1) readonly buffer inputs_Buffer {
    vec4 data[];
} inputs;
layout(std430, binding = 0) buffer counts_Buffer {
    uint data[];
} counts;
layout(std430, binding = 2) buffer raw_Buffer {
    uint data[];
} raw;

shared uint[64] tile;

float facet_fmod(float x, float y) { return x - y * trunc(x / y); }

float weight(float x)
{
    return (fract(x) * inversesqrt(x + 1.0)) + facet_fmod(x, 3.0);
}

void histogram(uvec3 id, uint gi)
{
    tile[gi] = 0u;
    memoryBarrierShared();
    barrier();
    if (id.x >= count) {
        return;
    }
    vec4 v = inputs.data[id.x] * vec4(scale);
    uint bin = uint(clamp(v.x, 0.0, 1.0) * 63.0);
    uint old;
    old = atomicAdd(tile[bin], 1u);
    memoryBarrierShared();
    barrier();
    for (int i = 0; i < 4; ++i) {
        if (i == 2) {
            continue;
        }
        v.y += weight(float(i)) * mix(v.z, v.w, 0.5);
    }
    switch (gi % 3u) {
        case 0u:
            v.x = 1.0;
            break;
        case 1u:
            v.x = 2.0;
            break;
        default:
            break;
    }
    atomicAdd(counts.data[gi], tile[gi]);
    raw.data[((gi * 4u) >> 2)] = floatBitsToUint(v.y);
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    uint gi = gl_LocalInvocationIndex;
    histogram(id, gi);
}
