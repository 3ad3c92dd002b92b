// The intrinsic library a renderer uses: math, geometry, interpolation, matrices, bit casts and bit
// counting, derivatives, atomics and barriers (in a compute shader).
float3 math(float3 v, float x, float y) {
    float3 a = abs(v) + sign(v) + floor(v) + ceil(v) + frac(v) + round(v) + trunc(v);
    float3 b = sqrt(abs(v)) + rsqrt(abs(v) + 1) + exp(v) + exp2(v) + log(abs(v) + 1) + log2(abs(v) + 1) + log10(abs(v) + 1);
    float3 c = pow(abs(v), 2.2) + fmod(v, 2.0) + min(v, 1) + max(v, 0) + clamp(v, 0, 1) + saturate(v);
    float3 t = sin(v) + cos(v) + tan(v) + asin(saturate(v)) + acos(saturate(v)) + atan(v) + atan2(v, v + 1);
    float3 h = sinh(v) + cosh(v) + tanh(v) + rcp(v + 1) + mad(v, v, v);
    float s = sin(x), co = cos(x);
    return a + b + c + t + h + s + co + step(x, y) + smoothstep(0, 1, x) + lerp(x, y, 0.5);
}

float3 geometry(float3 n, float3 i, float3 p, float3 q) {
    float3 r = reflect(i, n) + refract(i, n, 1.0 / 1.5);
    float3 c = cross(n, i);
    float d = dot(n, i) + length(p) + distance(p, q);
    float3 f = faceforward(n, i, n);
    return normalize(r + c + f) * d;
}

float4 matrices(float4x4 m, float3x3 r, float4 v) {
    float4 a = mul(m, v);
    float4 b = mul(v, m);
    float4x4 t = transpose(m);
    float det = determinant(r);
    float3x3 rr = mul(r, r);
    return a + b + t[0] + det + rr[0].x;
}

uint bitsAndCasts(float f, uint u, int i, float3 v) {
    uint asU = asuint(f);
    float asF = asfloat(u);
    int asI = asint(f);
    float3 vf = asfloat(asuint(v));
    uint counted = countbits(u) + firstbithigh(u) + firstbitlow(u) + reversebits(u);
    bool anyNeg = any(v < 0);
    bool allPos = all(v > 0);
    uint half2 = f32tof16(f);
    float back = f16tof32(half2);
    return asU + uint(asF) + uint(asI) + uint(vf.x) + counted + (anyNeg ? 1u : 0u) + (allPos ? 2u : 0u) + uint(back) + uint(isnan(f)) + uint(isinf(f));
}

float edgeDetect(float luma, float2 uv) {
    float dx = ddx(luma);
    float dy = ddy(luma);
    float2 duv = ddx_fine(uv) + ddy_coarse(uv);
    return fwidth(luma) + abs(dx) + abs(dy) + length(duv);
}

RWStructuredBuffer<uint> gHistogram;
RWByteAddressBuffer gCounters;
groupshared uint gsBins[64];
groupshared int gsMin;

[shader("compute")]
[numthreads(64, 1, 1)]
void histogram(uint3 tid : SV_DispatchThreadID, uint gi : SV_GroupIndex) {
    gsBins[gi] = 0;
    if (gi == 0) gsMin = 0x7FFFFFFF;
    GroupMemoryBarrierWithGroupSync();
    uint bin = tid.x % 64;
    uint previous;
    InterlockedAdd(gsBins[bin], 1);
    InterlockedAdd(gsBins[(bin + 1) % 64], 1, previous);
    InterlockedMin(gsMin, int(tid.x));
    InterlockedMax(gsBins[0], previous);
    InterlockedOr(gsBins[1], 1u << (tid.x % 32));
    InterlockedAnd(gsBins[2], ~1u);
    InterlockedXor(gsBins[3], tid.x);
    uint old;
    InterlockedExchange(gsBins[4], tid.x, old);
    InterlockedCompareExchange(gsBins[5], 0, tid.x, old);
    InterlockedCompareStore(gsBins[6], 0, tid.x);
    GroupMemoryBarrier();
    DeviceMemoryBarrier();
    AllMemoryBarrier();
    DeviceMemoryBarrierWithGroupSync();
    AllMemoryBarrierWithGroupSync();
    if (gi < 64) InterlockedAdd(gHistogram[gi], gsBins[gi]);
    gCounters.InterlockedAdd(0, 1);
}
