// Parameter blocks: global ParameterBlock<T> of a concrete struct (with resources inside), entry-point
// parameter blocks, and a ParameterBlock<T> of a generic type parameter whose members come from its bound.
struct ViewParams {
    float4x4 viewProj;
    float3 cameraPos;
    Texture2D blueNoise;
    SamplerState pointSampler;
};

interface ISurface {
    float4 shade(float2 uv, float3 n);
};

struct TexturedSurface : ISurface {
    Texture2D albedo;
    Texture2D normalMap;
    SamplerState sampler;
    float4 tint;
    float4 shade(float2 uv, float3 n) { return albedo.Sample(sampler, uv) * tint * saturate(n.z); }
};

struct FlatSurface : ISurface {
    float4 color;
    float4 shade(float2 uv, float3 n) { return color; }
};

ParameterBlock<ViewParams> gView;
ParameterBlock<TexturedSurface> gDefaultSurface;

float noise(float2 pixel) { return gView.blueNoise.SampleLevel(gView.pointSampler, pixel / 64.0, 0).r; }

[shader("fragment")]
float4 shadeDefault(float4 pos : SV_Position, float2 uv : TEXCOORD0, float3 n : NORMAL) : SV_Target {
    return gDefaultSurface.shade(uv, n) + noise(pos.xy) / 255.0;
}

[shader("fragment")]
float4 shadeFlat(uniform ParameterBlock<FlatSurface> surface, float2 uv : TEXCOORD0) : SV_Target {
    return surface.color * surface.shade(uv, float3(0, 0, 1));
}

[shader("fragment")]
float4 shadeAny<S : ISurface>(uniform ParameterBlock<S> surface, float2 uv : TEXCOORD0, float3 n : NORMAL) : SV_Target {
    float3 toCamera = normalize(gView.cameraPos);
    return surface.shade(uv, n) * saturate(dot(n, toCamera));
}
