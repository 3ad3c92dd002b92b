//FACETC-ARGS: -entry fs -stage fragment
// A ConstantBuffer<T> whose T holds a texture and a sampler (Slang): T's data in the constant buffer, the
// texture and sampler bound beside it (Vulkan: separate bindings of set 0; GL: one combined sampler unit).
struct Surface {
    float4 tint;
    Texture2D albedo;
    SamplerState linear;
};

ConstantBuffer<Surface> surface;

[shader("fragment")]
float4 fs(float2 uv : TEXCOORD0) : SV_Target {
    return surface.albedo.Sample(surface.linear, uv) * surface.tint;
}
