// Matrix constructors from row vectors and from scalars, a scalar times a matrix, and a matrix's row swizzled.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x3 m = float2x3(float3(1, 2, 3), float3(4, 5, 6));
    float2x3 s = 2.0 * m;
    float3x3 identity = float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1);
    float3 v = mul(identity, float3(7, 8, 9));
    outputBuffer[0] = s[0][2];
    outputBuffer[1] = s[1][0];
    outputBuffer[2] = m[1].zyx.x;
    outputBuffer[3] = v.y;
    outputBuffer[4] = m[0].x + m[1].z;
    outputBuffer[5] = dot(m[0], m[1]);
}
