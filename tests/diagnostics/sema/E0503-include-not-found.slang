// A module split over files: the part named here exists neither next to this file nor on the search path.
module shading;
__include "shading-brdf-missing.slang";

float3 shade(float3 n, float3 l) { return max(dot(n, l), 0.0); }
