//FACETC-ARGS: -entry vsMain -stage vertex -entry fsMain -stage fragment
// A vertex and a fragment shader sharing a varying struct: SV_Position becomes gl_Position / gl_FragCoord,
// the other fields get the same locations on both sides; integer varyings are flat; SV_Target1 is location 1;
// the fragment entry's uniform parameter joins the loose parameters after the cbuffer.
struct VsIn { float3 position : POSITION; float3 normal : NORMAL; float2 uv : TEXCOORD0; };
struct VsOut {
    float4 position : SV_Position;
    float3 normal : NORMAL;
    float2 uv : TEXCOORD0;
    nointerpolation uint material : MATERIAL;
};
struct FsOut { float4 color : SV_Target0; float4 normal : SV_Target1; };

cbuffer Frame { float4x4 viewProj; float time; };
float4 tint;       // loose uniforms: the vertex stage reads tint and scale, the fragment stage tint only
float scale;

[shader("vertex")]
VsOut vsMain(VsIn input, uint instance : SV_InstanceID) {
    VsOut o;
    o.position = mul(viewProj, float4(input.position * scale, 1.0)) + tint;
    o.normal = input.normal;
    o.uv = input.uv + time;
    o.material = instance;
    return o;
}

[shader("fragment")]
FsOut fsMain(VsOut v, bool front : SV_IsFrontFace, uniform float4 fogColor) {
    FsOut o;
    float3 n = normalize(v.normal) * (front ? 1.0 : -1.0);
    o.color = float4(v.uv, v.position.z, float(v.material)) * tint;
    o.normal = float4(n * 0.5 + 0.5, 1) + fogColor;
    if (o.color.a < 0.0) discard;
    return o;
}
