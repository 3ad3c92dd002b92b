#version 450
layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;
layout(set = 0, binding = 1, rgba8) uniform image2D color;
layout(set = 0, binding = 4) uniform samplerBuffer palette;
layout(set = 0, binding = 2, rg8_snorm) uniform image2D normals;
layout(set = 0, binding = 3, r8_snorm) uniform imageBuffer weights;
layout(std430, set = 0, binding = 5) buffer outputBuffer_Buffer {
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
