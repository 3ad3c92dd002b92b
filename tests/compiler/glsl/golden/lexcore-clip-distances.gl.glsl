// entry vsMain
#version 450 core

struct VsOut {
    vec4 position;
    vec2 clipB;
    float clipA;
    float[2] cull;
};

layout(location = 0) in vec4 in_p;
out float gl_ClipDistance[3];
out float gl_CullDistance[2];

VsOut vsMain(vec4 p)
{
    VsOut o;
    o.position = p;
    o.clipA = p.x;
    o.clipB = p.yz;
    o.cull[0] = p.w;
    o.cull[1] = -p.w;
    return o;
}

void main()
{
    vec4 p = in_p;
    VsOut result = vsMain(p);
    gl_Position = result.position;
    gl_ClipDistance[1] = result.clipB.x;
    gl_ClipDistance[2] = result.clipB.y;
    gl_ClipDistance[0] = result.clipA;
    gl_CullDistance[0] = result.cull[0];
    gl_CullDistance[1] = result.cull[1];
}
// entry fsMain
#version 450 core

in float gl_ClipDistance[3];
layout(location = 0) out vec4 out_target;

vec4 fsMain(vec2 clipB, float clipA)
{
    return vec4(clipA, clipB, 1.0);
}

void main()
{
    vec2 clipB = vec2(gl_ClipDistance[1], gl_ClipDistance[2]);
    float clipA = gl_ClipDistance[0];
    vec4 result = fsMain(clipB, clipA);
    out_target = result;
}
