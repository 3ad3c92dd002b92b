// Generic arguments given to a struct that takes none.
struct Light { float3 color; };
Light<float> gLight;
