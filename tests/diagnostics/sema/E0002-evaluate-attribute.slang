// EvaluateAttributeAtCentroid needs the input as an interpolant, which the entry's code does not see here: E0002.
[shader("fragment")]
float4 fsMain(float4 color : COLOR) : SV_Target { return EvaluateAttributeAtCentroid(color); }
