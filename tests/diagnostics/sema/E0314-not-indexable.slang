// A struct value cannot be indexed.
struct Light { float3 color; };
float3 first(Light light) { return light[0]; }
