//FACETC-ARGS: -entry fsMain -stage fragment
// SV_DepthLessEqual: gl_FragDepth redeclared with the depth_less layout; SV_Coverage written alone.
[shader("fragment")]
float4 fsMain(float4 position : SV_Position, out float depth : SV_DepthLessEqual, out uint mask : SV_Coverage) : SV_Target {
    depth = position.z * 0.5;
    mask = 0xFFFFFFFFu;
    return float4(depth, 0.0, 0.0, 1.0);
}
