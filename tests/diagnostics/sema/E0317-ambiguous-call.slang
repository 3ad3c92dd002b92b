// A scalar promotes to float2 and to float3 at the same cost.
float pick(float2 v) { return v.x; }
float pick(float3 v) { return v.y; }
float use() { return pick(1.0); }
