// A struct used as a generic bound.
struct Light { float3 color; };
float3 shade<L : Light>(L light) { return float3(0, 0, 0); }
