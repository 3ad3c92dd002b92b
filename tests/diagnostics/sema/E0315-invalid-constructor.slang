// float4 from five values.
float4 make() { return float4(1, 2, 3, 4, 5); }
