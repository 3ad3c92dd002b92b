// A type name used as a value.
struct Light { float3 color; };
float3 f() { return Light + 1; }
