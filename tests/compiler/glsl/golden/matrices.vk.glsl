#version 450
layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;

struct Transform {
    mat4 world;
    mat3x4 bones;
    mat2 uvRotation;
    mat4x3 normalToWorld;
};

layout(std140, set = 0, binding = 3) uniform Scene {
    layout(offset = 0) mat4 viewProj;
    layout(offset = 64) mat3 normalMatrix;
    layout(offset = 112, row_major) mat2x3 uvFromWorld;
};
layout(std430, set = 0, binding = 1) readonly buffer transforms_Buffer {
    Transform data[];
} transforms;
layout(std430, set = 0, binding = 2) buffer results_Buffer {
    vec4 data[];
} results;

ivec2[2] facet_matrix_mul(ivec2[2] a, ivec2[2] b) {
    ivec2[2] r;
    for (int i = 0; i < 2; ++i) r[i] = a[i] * b[i];
    return r;
}
ivec2[2] facet_matrix_sub(ivec2[2] a, ivec2[2] b) {
    ivec2[2] r;
    for (int i = 0; i < 2; ++i) r[i] = a[i] - b[i];
    return r;
}
ivec2 facet_vector_times_matrix(ivec2 v, ivec2[2] m) {
    ivec2 o = ivec2(0);
    for (int r = 0; r < 2; ++r) o += m[r] * v[r];
    return o;
}
ivec2 facet_matrix_times_vector(ivec2[2] m, ivec2 v) {
    ivec2 o;
    for (int r = 0; r < 2; ++r) o[r] = m[r][0] * v[0] + m[r][1] * v[1];
    return o;
}

void csMain(uvec3 id)
{
    Transform t = transforms.data[id.x];
    vec4 p = vec4(1.0, 2.0, 3.0, 1.0);
    vec4 world = (p * t.world);
    vec4 clip = (world * viewProj);
    vec4 rowTimes = (t.world * p);
    mat4 both = (viewProj * t.world);
    mat4 scaled = matrixCompMult(t.world, both);
    mat4 zero = mat4(vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0));
    vec3 n = (vec3(0.0, 0.0, 1.0) * normalMatrix);
    vec3 bone = (p * t.bones);
    vec2 uv = (vec2(0.5, 0.5) * t.uvRotation) + (world.xyz * uvFromWorld);
    bone += (p * transpose(t.normalToWorld)) + transpose(t.normalToWorld)[2].xyz;
    mat2 m2 = mat2(1.0, 2.0, 3.0, 4.0);
    float row = (t.world[1][2] + m2[0].y) + determinant(m2);
    mat4 tr = transpose(scaled) + zero;
    ivec2[2] im = facet_matrix_sub(facet_matrix_mul(ivec2[2](ivec2(1, 2), ivec2(3, 4)), ivec2[2](ivec2(2), ivec2(2))), ivec2[2](ivec2(1, 0), ivec2(0, 1)));
    ivec2 iv = facet_matrix_times_vector(im, ivec2(1, -1)) + facet_vector_times_matrix(ivec2(2, 3), im);
    row += float(iv.x + im[1][0]);
    results.data[id.x] = (((((clip + rowTimes) + tr[0]) + vec4(n, row)) + vec4(bone, 0.0)) + vec4(uv, 0.0, 0.0)) + both[3];
}

void main()
{
    uvec3 id = gl_GlobalInvocationID;
    csMain(id);
}
