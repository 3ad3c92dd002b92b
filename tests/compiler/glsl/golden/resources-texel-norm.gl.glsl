#version 450 core
layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;
layout(binding = 0, rgba8) uniform image2D color;
layout(binding = 0) uniform samplerBuffer palette;
layout(binding = 1, rg8_snorm) uniform image2D normals;
layout(binding = 2, r8_snorm) uniform imageBuffer weights;
layout(std430, binding = 0) buffer outputBuffer_Buffer {
    float data[];
} outputBuffer;

void computeMain(uvec3 id)
{
    imageStore(color, ivec2(uvec2(0u, 0u)), texelFetch(palette, 2));
    imageStore(normals, ivec2(uvec2(1u, 1u)), vec4(vec2(-0.5, 0.5), 0.0, 0.0));
    imageStore(weights, 3, vec4(-1.0, 0.0, 0.0, 0.0));
    outputBuffer.data[0] = (imageLoad(color, ivec2(uvec2(0u, 0u))).x + imageLoad(normals, ivec2(uvec2(1u, 1u))).xy.y) + imageLoad(weights, 3).x;
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    computeMain(id);
}
