// entry vsMain
#version 450
#extension GL_ARB_shader_draw_parameters : require

struct VsOut {
    vec4 position;
    vec3 normal;
    vec2 uv;
    uint material;
};

struct VsIn {
    vec3 position;
    vec3 normal;
    vec2 uv;
};

layout(std140, set = 0, binding = 0) uniform Globals_vertex {
    layout(offset = 0) vec4 tint;
    layout(offset = 16) float scale;
} globals;

layout(std140, set = 0, binding = 1) uniform Frame {
    layout(offset = 0) mat4 viewProj;
    layout(offset = 64) float time;
};

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 0) out vec3 out_normal;
layout(location = 1) out vec2 out_uv;
layout(location = 2) flat out uint out_material;

VsOut vsMain(VsIn input_1, uint instance)
{
    VsOut o;
    o.position = (vec4(input_1.position * vec3(globals.scale), 1.0) * viewProj) + globals.tint;
    o.normal = input_1.normal;
    o.uv = input_1.uv + vec2(time);
    o.material = instance;
    return o;
}

void main()
{
    VsIn input_1;
    input_1.position = in_position;
    input_1.normal = in_normal;
    input_1.uv = in_uv;
    uint instance = uint(gl_InstanceIndex - gl_BaseInstanceARB);
    VsOut result = vsMain(input_1, instance);
    gl_Position = result.position;
    out_normal = result.normal;
    out_uv = result.uv;
    out_material = result.material;
}
// entry fsMain
#version 450

struct FsOut {
    vec4 color;
    vec4 normal;
};

struct VsOut {
    vec4 position;
    vec3 normal;
    vec2 uv;
    uint material;
};

layout(std140, set = 0, binding = 0) uniform Globals_fragment {
    layout(offset = 0) vec4 tint;
    layout(offset = 32) vec4 fogColor;
} globals;

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec2 in_uv;
layout(location = 2) flat in uint in_material;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_normal;

FsOut fsMain(VsOut v, bool front)
{
    FsOut o;
    vec3 n = normalize(v.normal) * vec3(front ? 1.0 : (-1.0));
    o.color = vec4(v.uv, v.position.z, float(v.material)) * globals.tint;
    o.normal = vec4((n * vec3(0.5)) + vec3(0.5), 1.0) + globals.fogColor;
    if (o.color.w < 0.0) {
        discard;
    }
    return o;
}

void main()
{
    VsOut v;
    v.position = gl_FragCoord;
    v.normal = in_normal;
    v.uv = in_uv;
    v.material = in_material;
    bool front = gl_FrontFacing;
    FsOut result = fsMain(v, front);
    out_color = result.color;
    out_normal = result.normal;
}
