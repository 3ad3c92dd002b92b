// No overload takes a struct argument.
struct Light { float3 color; };
float3 tint(float3 c) { return c; }
float3 tint(float3 c, float k) { return c * k; }
float3 shade(Light light) { return tint(light); }
