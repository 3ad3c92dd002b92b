// A field the struct does not have.
struct Light { float3 color; };
float3 intensityOf(Light light) { return light.intensity; }
