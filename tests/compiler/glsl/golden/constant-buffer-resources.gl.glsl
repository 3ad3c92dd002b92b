#version 450 core

struct Surface {
    vec4 tint;
};

layout(std140, binding = 0) uniform surface_Block {
    Surface surface;
};

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_target;
layout(binding = 0) uniform sampler2D surface_albedo_linear;

vec4 fs(vec2 uv)
{
    return texture(surface_albedo_linear, uv) * surface.tint;
}

void main()
{
    vec2 uv = in_uv;
    vec4 result = fs(uv);
    out_target = result;
}
