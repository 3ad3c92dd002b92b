//FACETC-ARGS: -entry csMain -stage compute
// HLSL intrinsics and operators with other GLSL spellings: lerp, frac, rsqrt, fmod, saturate, atan2,
// vector comparisons, scalar selects, bit casts, bit counts, integer/bool conversions, vector logic.
// A struct without data (GLSL needs a member: the emitter adds a placeholder) and an integer dot product
// (GLSL's dot is for floats: a helper).
struct Doubler { float apply(float x) { return 2 * x; } };
RWStructuredBuffer<float4> outFloats;
RWStructuredBuffer<uint4> outBits;

[numthreads(4, 1, 1)]
void csMain(uint3 id : SV_DispatchThreadID, uint3 local : SV_GroupThreadID, uint3 group : SV_GroupID) {
    float4 a = float4(id, 1) * 0.25 + 1;
    float4 b = float4(local.x, group.x, 2, 3);
    float4 r = lerp(a, b, 0.5) + frac(a) + rsqrt(b + 1) + fmod(a, b + 1);
    r += saturate(a - 1) + atan2(a, b) + step(a, b) + smoothstep(0, 1, a) + sign(a - b);
    r.x += log10(a.x) + exp2(a.y) + rcp(a.z) + mad(a.w, b.w, 1.0) + ldexp(a.x, 2.0);
    bool4 less = a < b;
    float4 picked = float4(less) * a + float4(a >= b) * b;
    r += picked + float4(a == b);
    bool anyLess = any(less) && !all(a > b);
    bool2 both = bool2(a.x > 0, a.y > 0) && bool2(b.x > 0, b.y > 0);
    uint bits = asuint(r.x) ^ countbits(id.x) ^ firstbithigh(id.x + 1) ^ reversebits(id.x);
    int clamped = clamp(int(r.y), -4, 4) + abs(int(r.z)) + min(int(id.x), 2);
    r.w = asfloat(asuint(r.w)) + float(anyLess) + float(both.x) + float(clamped) + float(bits & 1);
    r += float4(isnan(r)) + (r.x > 1 ? r : a);
    Doubler d;
    r.x = d.apply(r.x) + float(dot(int3(id), int3(1, 2, 3)));
    outFloats[id.x] = r;
    outBits[id.x] = uint4(bits, uint(clamped), uint(anyLess), asuint(float(id.x)));
}
