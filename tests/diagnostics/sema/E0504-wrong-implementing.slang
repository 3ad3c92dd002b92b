// The included file says it is part of module `lighting`, so it cannot be a part of `shading`.
module shading;
__include "lighting_part.slang";

float3 shade(float3 n, float3 l) { return max(dot(n, l), 0.0); }
