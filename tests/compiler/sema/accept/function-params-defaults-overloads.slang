// Functions: in/out/inout parameters, default arguments, overloads by parameter type and count (the best
// conversion wins), forward declarations, and recursion-free helpers calling each other in any order.
float3 fresnel(float3 f0, float cosTheta);  // declared before, defined below

float3 shade(float3 albedo, float3 n, float3 l, float3 v, float roughness = 0.5, float3 f0 = float3(0.04, 0.04, 0.04)) {
    float3 h = normalize(l + v);
    return albedo * saturate(dot(n, l)) + fresnel(f0, saturate(dot(h, v))) * (1 - roughness);
}

float3 fresnel(float3 f0, float cosTheta) { return f0 + (1 - f0) * pow(1 - cosTheta, 5); }

// Overloads: by scalar kind, by vector size, by count.
float remap(float x) { return x * 0.5 + 0.5; }
float2 remap(float2 x) { return x * 0.5 + 0.5; }
int remap(int x) { return x / 2; }
float remap(float x, float lo, float hi) { return (x - lo) / (hi - lo); }

void decompose(float4x4 m, out float3 translation, out float3 scale) {
    translation = m._14_24_34;
    scale = float3(length(m._11_21_31), length(m._12_22_32), length(m._13_23_33));
}

void accumulate(inout float3 sum, inout float weight, float3 sample, in float w = 1.0) {
    sum += sample * w;
    weight += w;
}

float3 use(float4x4 m, float3 n, float3 l, float3 v) {
    float3 t, s;
    decompose(m, t, s);
    float3 sum = 0;
    float weight = 0;
    accumulate(sum, weight, shade(t, n, l, v));
    accumulate(sum, weight, shade(s, n, l, v, 0.9), 0.5);
    accumulate(sum, weight, shade(s, n, l, v, 0.1, float3(1, 0.8, 0.3)));
    float a = remap(0.25);
    float2 b = remap(float2(0.1, 0.2));
    int c = remap(7);
    float d = remap(5.0, 0.0, 10.0);
    return sum / weight + a + float3(b, c) + d;
}
