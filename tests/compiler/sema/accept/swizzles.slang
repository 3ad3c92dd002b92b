// Swizzles: reading, repeating and reordering components, both component sets, writing through a swizzle,
// matrix element swizzles, and swizzles of scalars and of expressions.
float4 swizzle(float4 color, float3 n, float2 uv) {
    float3 rgb = color.rgb;
    float3 bgr = color.bgr;
    float2 xx = uv.xx;
    float4 wzyx = color.wzyx;
    float3 up = n.yzx;
    float4 rgba;
    rgba.rgb = rgb * 0.5;
    rgba.a = 1.0;
    rgba.xy += uv;
    float4 broad = uv.xyxy;
    float s = 2.0;
    float3 fromScalar = s.xxx;
    float3 chained = color.xyz.zyx.xxy;
    float len = (n * 2).z;
    return rgba + broad + float4(fromScalar + chained + up + bgr + float3(xx, len), wzyx.w);
}

float3 matrixElements(float4x4 m) {
    float3 translation = float3(m._14, m._24, m._34);
    float2 diag = m._m00_m11;
    float3 row0 = m._11_12_13;
    return translation + row0 + float3(diag, 0);
}

void writeMask(inout float4 target, float3 value) {
    target.xyz = value;
    target.w = 1;
    target.zw = target.wz;
}
