// A float2 has no z component.
float3 widen(float2 v) { return v.xyz; }
