#version 450
#extension GL_EXT_samplerless_texture_functions : require

layout(std140, set = 0, binding = 0) uniform Globals_fragment {
    layout(offset = 0) vec4 tint;
} globals;
layout(set = 0, binding = 3) uniform texture2D albedo;
layout(set = 0, binding = 4) uniform sampler linearSampler;
layout(set = 0, binding = 5) uniform texture2D mask;
layout(set = 0, binding = 1) uniform texture2D gDetail;
layout(set = 0, binding = 2) uniform sampler gDetailSampler;

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_target;

vec4 sampleIt(vec2 uv)
{
    return texture(sampler2D(albedo, linearSampler), uv);
}

vec4 sampleIt_1(vec2 uv)
{
    return texture(sampler2D(gDetail, gDetailSampler), uv);
}

vec4 fragmentMain(vec2 uv)
{
    vec4 base = texture(sampler2D(albedo, linearSampler), uv);
    float m = texelFetch(mask, ivec3(0, 0, 0).xy, ivec3(0, 0, 0).z).x;
    return (((base * globals.tint) * vec4(m)) + sampleIt(uv * vec2(2.0))) + sampleIt_1(uv);
}

void main()
{
    vec2 uv = in_uv;
    vec4 result = fragmentMain(uv);
    out_target = result;
}
