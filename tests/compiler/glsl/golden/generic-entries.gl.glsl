// entry vsMain
#version 450 core
#extension GL_ARB_shader_draw_parameters : require

struct VsOut {
    vec4 position;
    vec3 color;
};

struct Half {
    int empty;
};

layout(location = 0) out vec3 out_color;

vec3 Half_shade(Half self, vec3 c)
{
    return c * vec3(0.5);
}

VsOut vsMain(uint id)
{
    Half v;
    VsOut o;
    o.position = vec4(float(id), 0.0, 0.0, 1.0);
    o.color = Half_shade(v, vec3(1.0, 1.0, 1.0));
    return o;
}

void main()
{
    uint id = uint(gl_VertexID - gl_BaseVertexARB);
    VsOut result = vsMain(id);
    gl_Position = result.position;
    out_color = result.color;
}
// entry fsMain
#version 450 core

struct VsOut {
    vec4 position;
    vec3 color;
};

struct Twice {
    int empty;
};

layout(location = 0) in vec3 in_color;
layout(location = 0) out vec4 out_target;

vec3 Twice_shade(Twice self, vec3 c)
{
    return c * vec3(2.0);
}

vec4 fsMain(VsOut input_1)
{
    Twice f;
    return vec4(Twice_shade(f, input_1.color) * vec3(3.0), 1.0);
}

void main()
{
    VsOut input_1;
    input_1.position = gl_FragCoord;
    input_1.color = in_color;
    vec4 result = fsMain(input_1);
    out_target = result;
}
