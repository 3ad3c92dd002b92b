// entry vsMain
#version 450 core

struct VsOut {
    vec4 position;
    vec3 normal;
    vec2 uv;
    vec4 color;
};

layout(std140, binding = 0) uniform Frame {
    layout(offset = 0, row_major) mat2 rotation;
    layout(offset = 32) vec4 tint;
};

layout(location = 1) in vec3 in_position;
layout(location = 0) in vec2 in_uv;
layout(location = 3) out vec3 out_normal;
layout(location = 0) out vec2 out_uv;
layout(location = 5) out vec4 out_color;

VsOut vsMain(vec3 position, vec2 uv)
{
    VsOut o;
    o.position = vec4((position.xy * rotation), position.z, 1.0);
    o.normal = vec3(0.0, 0.0, 1.0);
    o.uv = uv;
    o.color = tint;
    return o;
}

void main()
{
    vec3 position = in_position;
    vec2 uv = in_uv;
    VsOut result = vsMain(position, uv);
    gl_Position = result.position;
    out_normal = result.normal;
    out_uv = result.uv;
    out_color = result.color;
}
// entry fsMain
#version 450 core

struct FsOut {
    vec4 color;
    vec4 blend;
};

struct VsOut {
    vec4 position;
    vec3 normal;
    vec2 uv;
    vec4 color;
};

layout(location = 3) in vec3 in_normal;
layout(location = 0) in vec2 in_uv;
layout(location = 5) in vec4 in_color;
layout(location = 0, index = 0) out vec4 out_color;
layout(location = 0, index = 1) out vec4 out_blend;
layout(binding = 0) uniform sampler2D albedo_linearSampler;

FsOut fsMain(VsOut v)
{
    FsOut o;
    o.color = texture(albedo_linearSampler, v.uv) * v.color;
    o.blend = vec4(v.normal, 1.0);
    return o;
}

void main()
{
    VsOut v;
    v.position = gl_FragCoord;
    v.normal = in_normal;
    v.uv = in_uv;
    v.color = in_color;
    FsOut result = fsMain(v);
    out_color = result.color;
    out_blend = result.blend;
}
