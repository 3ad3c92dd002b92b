#version 450 core

layout(depth_less) out float gl_FragDepth;
layout(location = 0) out vec4 out_target;

vec4 fsMain(vec4 position, out float depth, out uint mask)
{
    depth = position.z * 0.5;
    mask = 4294967295u;
    return vec4(depth, 0.0, 0.0, 1.0);
}

void main()
{
    vec4 position = gl_FragCoord;
    float depth;
    uint mask;
    vec4 result = fsMain(position, depth, mask);
    gl_FragDepth = depth;
    gl_SampleMask[0] = int(mask);
    out_target = result;
}
