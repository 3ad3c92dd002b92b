// Enums: unscoped (cases visible outside) and `enum class` (qualified), explicit values, an underlying type,
// switching on cases, comparing, and converting to integers.
enum BlendMode { Opaque, AlphaTest, Translucent = 4, Additive };

enum class TonemapOperator : uint {
    Linear = 0,
    Reinhard = 1,
    Aces = 2,
};

cbuffer Post {
    int gBlend;
    uint gTonemap;
};

float3 tonemap(float3 hdr, TonemapOperator op) {
    switch (op) {
        case TonemapOperator::Reinhard: return hdr / (1.0 + hdr);
        case TonemapOperator::Aces: {
            float3 x = hdr * 0.6;
            return saturate((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14));
        }
        default: return saturate(hdr);
    }
}

float4 blend(float4 src, float4 dst, BlendMode mode) {
    if (mode == Opaque) return src;
    if (mode == AlphaTest) return src.a < 0.5 ? dst : src;
    if (mode == BlendMode::Additive) return src + dst;
    return lerp(dst, src, src.a);
}

int modeBits(BlendMode mode) { return int(mode) << 2 | (mode >= Translucent ? 1 : 0); }

float4 post(float4 color, float4 background) {
    float3 mapped = tonemap(color.rgb, (TonemapOperator)gTonemap);
    return blend(float4(mapped, color.a), background, (BlendMode)gBlend) + modeBits(Additive);
}
