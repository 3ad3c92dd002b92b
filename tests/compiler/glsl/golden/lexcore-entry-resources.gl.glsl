#version 450 core

layout(std140, binding = 0) uniform Globals_fragment {
    layout(offset = 0) vec4 tint;
} globals;

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_target;
layout(binding = 1) uniform sampler2D albedo_linearSampler;
layout(binding = 0) uniform sampler2D gDetail_gDetailSampler;
layout(binding = 2) uniform sampler2D mask_fetch;

vec4 sampleIt(vec2 uv)
{
    return texture(albedo_linearSampler, uv);
}

vec4 sampleIt_1(vec2 uv)
{
    return texture(gDetail_gDetailSampler, uv);
}

vec4 fragmentMain(vec2 uv)
{
    vec4 base = texture(albedo_linearSampler, uv);
    float m = texelFetch(mask_fetch, ivec3(0, 0, 0).xy, ivec3(0, 0, 0).z).x;
    return (((base * globals.tint) * vec4(m)) + sampleIt(uv * vec2(2.0))) + sampleIt_1(uv);
}

void main()
{
    vec2 uv = in_uv;
    vec4 result = fragmentMain(uv);
    out_target = result;
}
