#version 450
#extension GL_EXT_samplerless_texture_functions : require
layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;

struct Material {
    float roughness;
};

layout(std140, set = 1, binding = 0) uniform material_Block {
    Material material;
};
layout(set = 0, binding = 1) uniform sampler2D albedo;
layout(set = 0, binding = 2) uniform samplerCube sky;
layout(set = 0, binding = 3) uniform sampler2DArray layers;
layout(set = 0, binding = 4) uniform sampler1D ramp;
layout(set = 0, binding = 5) uniform texture2D shadowMap;
layout(set = 0, binding = 6) uniform samplerShadow shadowSampler;
layout(set = 0, binding = 7) uniform texture1DArray lines;
layout(set = 0, binding = 8) uniform sampler linearSampler;
layout(set = 0, binding = 9, rgba32f) uniform image1DArray strips;
layout(set = 1, binding = 1) uniform sampler2D material_normals;
layout(std430, set = 0, binding = 10) buffer outputBuffer_Buffer {
    float data[];
} outputBuffer;

void computeMain(uvec3 id)
{
    vec4 c = textureLod(albedo, vec2(0.25, 0.75), 1.0);
    c += textureGradOffset(albedo, vec2(0.5, 0.5), vec2(0.01, 0.0), vec2(0.0, 0.01), ivec2(1, 0));
    c += texelFetch(albedo, ivec3(1, 2, 0).xy, ivec3(1, 2, 0).z) + texelFetch(albedo, ivec2(uvec2(3u, 1u)), 0);
    c += textureLod(sky, vec3(0.0, 1.0, 0.0), 0.0);
    vec3 l = textureLod(layers, vec3(0.5, 0.5, 2.0), 0.0).xyz;
    float r = textureLod(ramp, 0.5, 0.0).x;
    float lit = textureLod(sampler2DShadow(shadowMap, shadowSampler), vec3(vec2(0.5, 0.5), 0.25), 0.0);
    vec4 line = textureLod(sampler1DArray(lines, linearSampler), vec2(0.5, 1.0), 0.0) + texelFetch(lines, ivec3(2, 1, 0).xy, ivec3(2, 1, 0).z);
    imageStore(strips, ivec2(uvec2(4u, 1u)), line + imageLoad(strips, ivec2(uvec2(0u, 0u))));
    c += textureLod(material_normals, vec2(0.5, 0.5), 0.0) * vec4(material.roughness);
    uint w;
    uint h;
    uint count;
    uint levels;
    (w = uint(textureSize(albedo, int(0)).x), h = uint(textureSize(albedo, int(0)).y), levels = uint(textureQueryLevels(albedo)));
    (w = uint(textureSize(layers, 0).x), h = uint(textureSize(layers, 0).y), count = uint(textureSize(layers, 0).z));
    (w = uint(imageSize(strips).x), count = uint(imageSize(strips).y));
    outputBuffer.data[id.x] = ((((c.x + l.y) + r) + lit) + line.z) + float(((w + h) + count) + levels);
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    computeMain(id);
}
