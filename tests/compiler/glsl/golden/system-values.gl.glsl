// entry vsMain
#version 450 core
#extension GL_ARB_shader_draw_parameters : require

struct VsOut {
    vec4 position;
    vec2 clip;
    float cull;
    uint id;
};

layout(location = 0) in vec3 in_position;
out float gl_ClipDistance[2];
out float gl_CullDistance[1];
layout(location = 0) flat out uint out_id;

VsOut vsMain(vec3 position, uint vertex, uint instance)
{
    VsOut o;
    o.position = vec4(position, 1.0);
    o.clip = vec2(position.x + 1.0, 1.0 - position.x);
    o.cull = position.y + 2.0;
    o.id = (vertex * 16u) + instance;
    return o;
}

void main()
{
    vec3 position = in_position;
    uint vertex = uint(gl_VertexID - gl_BaseVertexARB);
    uint instance = uint(gl_InstanceID);
    VsOut result = vsMain(position, vertex, instance);
    gl_Position = result.position;
    gl_ClipDistance[0] = result.clip.x;
    gl_ClipDistance[1] = result.clip.y;
    gl_CullDistance[0] = result.cull;
    out_id = result.id;
}
// entry fsMain
#version 450 core

struct FsOut {
    vec4 color;
    float depth;
    uint mask;
};

struct FsIn {
    vec4 position;
    vec2 clip;
    uint id;
};

in float gl_ClipDistance[2];
layout(location = 0) flat in uint in_id;
layout(location = 0) out vec4 out_color;
layout(depth_greater) out float gl_FragDepth;

FsOut fsMain(FsIn v, uint primitive, uint sample_1, uint coverage, bool front)
{
    FsOut o;
    o.color = vec4(float(primitive), float(sample_1), v.clip.x + v.clip.y, front ? 1.0 : 0.0);
    o.depth = v.position.z + (float(v.id & 1u) * 0.25);
    o.mask = coverage & 1u;
    return o;
}

void main()
{
    FsIn v;
    v.position = gl_FragCoord;
    v.clip = vec2(gl_ClipDistance[0], gl_ClipDistance[1]);
    v.id = in_id;
    uint primitive = uint(gl_PrimitiveID);
    uint sample_1 = uint(gl_SampleID);
    uint coverage = uint(gl_SampleMaskIn[0]);
    bool front = gl_FrontFacing;
    FsOut result = fsMain(v, primitive, sample_1, coverage, front);
    out_color = result.color;
    gl_FragDepth = result.depth;
    gl_SampleMask[0] = int(result.mask);
}
