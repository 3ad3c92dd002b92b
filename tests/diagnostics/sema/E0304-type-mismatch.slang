// A struct does not convert to a vector.
struct Light { float3 color; };
float3 colorOf(Light light) {
    float3 c = light;
    return c;
}
