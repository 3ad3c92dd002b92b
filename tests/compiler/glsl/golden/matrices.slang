//FACETC-ARGS: -entry csMain -stage compute
// Matrices follow docs/layout.md: HLSL floatRxC is GLSL matRxC whose columns are the HLSL rows, so
// mul(m, v) is v * m, mul(v, m) is m * v, mul(a, b) is b * a, m[i] is row i, and `*` of two matrices is
// matrixCompMult; a splat fills every element. Matrices in std430 buffers and std140 blocks keep the layout's
// offsets and strides. column_major struct fields are stored transposed and read through transpose() (block
// members take layout(row_major)); integer matrices are arrays of their rows, with helpers for their operators.
struct Transform { float4x4 world; float3x4 bones; float2x2 uvRotation; column_major float3x4 normalToWorld; };
StructuredBuffer<Transform> transforms;
RWStructuredBuffer<float4> results;
cbuffer Scene { float4x4 viewProj; float3x3 normalMatrix; column_major float2x3 uvFromWorld; };

[numthreads(1, 1, 1)]
void csMain(uint3 id : SV_DispatchThreadID) {
    Transform t = transforms[id.x];
    float4 p = float4(1, 2, 3, 1);
    float4 world = mul(t.world, p);
    float4 clip = mul(viewProj, world);
    float4 rowTimes = mul(p, t.world);
    float4x4 both = mul(t.world, viewProj);
    float4x4 scaled = t.world * both;
    float4x4 zero = 0;
    float3 n = mul(normalMatrix, float3(0, 0, 1));
    float3 bone = mul(t.bones, p);
    float2 uv = mul(t.uvRotation, float2(0.5, 0.5)) + mul(uvFromWorld, world.xyz);
    bone += mul(t.normalToWorld, p) + t.normalToWorld[2];
    float2x2 m2 = float2x2(1, 2, 3, 4);
    float row = t.world[1][2] + m2[0].y + determinant(m2);
    float4x4 tr = transpose(scaled) + zero;
    int2x2 im = int2x2(1, 2, 3, 4) * 2 - int2x2(int2(1, 0), int2(0, 1));  // GLSL has no int matrices: ivec2[2]
    int2 iv = mul(im, int2(1, -1)) + mul(int2(2, 3), im);
    row += float(iv.x + im[1][0]);
    results[id.x] = clip + rowTimes + tr[0] + float4(n, row) + float4(bone, 0) + float4(uv, 0, 0) + both[3];
}
