// Brace initializers: for structs (nested), arrays (sized and sized by the initializer), vectors and
// matrices, and `{}` for zero.
struct Vertex {
    float3 position;
    float2 uv;
};

struct Triangle {
    Vertex v[3];
    int material;
};

static const float2 kPoissonDisk[4] = { float2(-0.94, -0.40), float2(0.95, -0.77), float2(-0.09, -0.93), float2(0.34, 0.29) };
static const float kWeights[] = { 0.227, 0.195, 0.122, 0.054, 0.016 };
static const int kOffsets[3] = { -1, 0, 1 };

float blur(Texture2D tex, SamplerState s, float2 uv, float2 texel) {
    float sum = tex.SampleLevel(s, uv, 0).r * kWeights[0];
    for (int i = 1; i < 5; ++i) {
        sum += tex.SampleLevel(s, uv + texel * i, 0).r * kWeights[i];
        sum += tex.SampleLevel(s, uv - texel * i, 0).r * kWeights[i];
    }
    return sum;
}

float shadow(Texture2D depth, SamplerState s, float2 uv, float z) {
    float lit = 0;
    for (int i = 0; i < 4; ++i) lit += depth.SampleLevel(s, uv + kPoissonDisk[i] / 700.0, 0).r > z ? 1.0 : 0.0;
    return lit / 4;
}

Triangle unitTriangle() {
    Vertex a = { float3(0, 0, 0), float2(0, 0) };
    Vertex b = { { 1, 0, 0 }, { 1, 0 } };
    Triangle t = { { a, b, { float3(0, 1, 0), float2(0, 1) } }, 3 };
    return t;
}

float3x3 basis() {
    float3x3 m = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    float4 zero = {};
    float3 v = { 1, 2, 3 };
    return m * (v.x + zero.w + kOffsets[2]);
}
