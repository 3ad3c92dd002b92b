#version 450

struct Surface {
    vec4 tint;
};

layout(std140, set = 0, binding = 1) uniform surface_Block {
    Surface surface;
};
layout(set = 0, binding = 2) uniform texture2D surface_albedo;
layout(set = 0, binding = 3) uniform sampler surface_linear;

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_target;

vec4 fs(vec2 uv)
{
    return texture(sampler2D(surface_albedo, surface_linear), uv) * surface.tint;
}

void main()
{
    vec2 uv = in_uv;
    vec4 result = fs(uv);
    out_target = result;
}
