#version 450 core

layout(std140, binding = 0) uniform Globals_fragment {
    layout(offset = 0) vec4 tint;
    layout(offset = 20) float exposure;
} globals;
layout(binding = 0, rgba32f) uniform image2D debugImage;

layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_dir;
layout(location = 0) out vec4 out_target;
layout(binding = 0) uniform sampler2D albedo_linearSampler;
layout(binding = 1) uniform sampler2D albedo_pointSampler;
layout(binding = 3) uniform sampler2D heights_linearSampler;
layout(binding = 4) uniform samplerCube sky_linearSampler;
layout(binding = 5) uniform sampler2DArray layers_linearSampler;
layout(binding = 6) uniform sampler2DShadow shadowMap_shadowSampler;
layout(binding = 2) uniform sampler2D albedo_fetch;

vec4 fsMain(vec2 uv, vec3 dir)
{
    vec4 c = texture(albedo_linearSampler, uv);
    c += textureOffset(albedo_pointSampler, uv, ivec2(1, 0));
    c += textureLod(albedo_linearSampler, uv, 2.0);
    c += textureGrad(albedo_linearSampler, uv, dFdx(uv), dFdy(uv));
    c += texture(albedo_linearSampler, uv, 0.5);
    float h = texture(heights_linearSampler, uv).x;
    c.xyz += texture(sky_linearSampler, dir).xyz * vec3(h);
    c += texture(layers_linearSampler, vec3(uv, 1.0));
    c.w *= texture(shadowMap_shadowSampler, vec3(uv, 0.5));
    c += textureGather(albedo_pointSampler, uv);
    c += texelFetch(albedo_fetch, ivec3(ivec2(uv * vec2(16.0)), 0).xy, ivec3(ivec2(uv * vec2(16.0)), 0).z);
    uint w;
    uint hgt;
    (w = uint(textureSize(albedo_fetch, 0).x), hgt = uint(textureSize(albedo_fetch, 0).y));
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
