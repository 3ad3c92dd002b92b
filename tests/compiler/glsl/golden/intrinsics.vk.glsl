#version 450
layout(local_size_x = 4, local_size_y = 1, local_size_z = 1) in;

struct Doubler {
    int empty;
};
layout(std430, set = 0, binding = 1) buffer outFloats_Buffer {
    vec4 data[];
} outFloats;
layout(std430, set = 0, binding = 2) buffer outBits_Buffer {
    uvec4 data[];
} outBits;

vec4 facet_fmod(vec4 x, vec4 y) { return x - y * trunc(x / y); }
int facet_dot(ivec3 a, ivec3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

float Doubler_apply(Doubler self, float x)
{
    return 2.0 * x;
}

void csMain(uvec3 id, uvec3 local, uvec3 group)
{
    vec4 a = (vec4(vec3(id), 1.0) * vec4(0.25)) + vec4(1.0);
    vec4 b = vec4(float(local.x), float(group.x), 2.0, 3.0);
    vec4 r = ((mix(a, b, vec4(0.5)) + fract(a)) + inversesqrt(b + vec4(1.0))) + facet_fmod(a, b + vec4(1.0));
    r += (((clamp(a - vec4(1.0), 0.0, 1.0) + atan(a, b)) + step(a, b)) + smoothstep(vec4(0.0), vec4(1.0), a)) + vec4(ivec4(sign(a - b)));
    r.x += ((((log(a.x) * 0.4342944819) + exp2(a.y)) + (1.0 / a.z)) + (a.w * b.w + 1.0)) + (a.x * exp2(2.0));
    bvec4 less = lessThan(a, b);
    vec4 picked = (vec4(less) * a) + (vec4(greaterThanEqual(a, b)) * b);
    r += picked + vec4(equal(a, b));
    bool anyLess = any(less) && (!all(greaterThan(a, b)));
    bvec2 both = bvec2(uvec2(bvec2(a.x > 0.0, a.y > 0.0)) & uvec2(bvec2(b.x > 0.0, b.y > 0.0)));
    uint bits = ((floatBitsToUint(r.x) ^ uint(bitCount(id.x))) ^ uint(findMSB(id.x + 1u))) ^ bitfieldReverse(id.x);
    int clamped = (clamp(int(r.y), -4, 4) + abs(int(r.z))) + min(int(id.x), 2);
    r.w = (((uintBitsToFloat(floatBitsToUint(r.w)) + float(anyLess)) + float(both.x)) + float(clamped)) + float(bits & 1u);
    r += vec4(isnan(r)) + ((r.x > 1.0) ? r : a);
    Doubler d;
    r.x = Doubler_apply(d, r.x) + float(facet_dot(ivec3(id), ivec3(1, 2, 3)));
    outFloats.data[id.x] = r;
    outBits.data[id.x] = uvec4(bits, uint(clamped), uint(anyLess), floatBitsToUint(float(id.x)));
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    uvec3 local = gl_LocalInvocationID;
    uvec3 group = gl_WorkGroupID;
    csMain(id, local, group);
}
