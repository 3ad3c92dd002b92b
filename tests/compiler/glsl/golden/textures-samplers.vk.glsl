#version 450
#extension GL_EXT_samplerless_texture_functions : require

layout(std140, set = 0, binding = 0) uniform Globals_fragment {
    layout(offset = 0) vec4 tint;
    layout(offset = 20) float exposure;
} globals;
layout(set = 0, binding = 1) uniform texture2D albedo;
layout(set = 0, binding = 5) uniform sampler linearSampler;
layout(set = 0, binding = 6) uniform sampler pointSampler;
layout(set = 0, binding = 2) uniform texture2D heights;
layout(set = 0, binding = 3) uniform textureCube sky;
layout(set = 0, binding = 4) uniform texture2DArray layers;
layout(set = 0, binding = 8) uniform texture2D shadowMap;
layout(set = 0, binding = 7) uniform samplerShadow shadowSampler;
layout(set = 0, binding = 9, rgba32f) uniform image2D debugImage;

layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_dir;
layout(location = 0) out vec4 out_target;

vec4 fsMain(vec2 uv, vec3 dir)
{
    vec4 c = texture(sampler2D(albedo, linearSampler), uv);
    c += textureOffset(sampler2D(albedo, pointSampler), uv, ivec2(1, 0));
    c += textureLod(sampler2D(albedo, linearSampler), uv, 2.0);
    c += textureGrad(sampler2D(albedo, linearSampler), uv, dFdx(uv), dFdy(uv));
    c += texture(sampler2D(albedo, linearSampler), uv, 0.5);
    float h = texture(sampler2D(heights, linearSampler), uv).x;
    c.xyz += texture(samplerCube(sky, linearSampler), dir).xyz * vec3(h);
    c += texture(sampler2DArray(layers, linearSampler), vec3(uv, 1.0));
    c.w *= texture(sampler2DShadow(shadowMap, shadowSampler), vec3(uv, 0.5));
    c += textureGather(sampler2D(albedo, pointSampler), uv);
    c += texelFetch(albedo, ivec3(ivec2(uv * vec2(16.0)), 0).xy, ivec3(ivec2(uv * vec2(16.0)), 0).z);
    uint w;
    uint hgt;
    (w = uint(textureSize(albedo, 0).x), hgt = uint(textureSize(albedo, 0).y));
    c.x += float(w + hgt);
    imageStore(debugImage, ivec2(uvec2(w / 2u, hgt / 2u)), c);
    return (c * globals.tint) * vec4(globals.exposure);
}

void main()
{
    vec2 uv = in_uv;
    vec3 dir = in_dir;
    vec4 result = fsMain(uv, dir);
    out_target = result;
}
