// A flat initializer list reads vectors and matrices component by component: `float2x2 m = {v, w}` takes both
// components of each row vector, `float4 p = {v, 3, 4}` continues after v's components.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

struct Quad { float a; float b; float c; float d; float e; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2 v = float2(1.0, 2.0);
    float2 w = float2(3.0, 4.0);
    float2x2 m = { v, w };
    float4 p = { v, 5.0, 6.0 };
    float3 q = { w.y, v };
    outputBuffer[0] = m[0][0];
    outputBuffer[1] = m[0][1];
    outputBuffer[2] = m[1][0];
    outputBuffer[3] = m[1][1];
    outputBuffer[4] = p.y + p.z * 10.0 + p.w * 100.0;
    outputBuffer[5] = q.x + q.z * 10.0;
    float4 rows[2] = { m, p.xy, 7.0, 8.0 };
    outputBuffer[6] = rows[0].w + rows[1].x * 10.0;
    outputBuffer[7] = rows[1].w;
    float3x2 big = { 1.0, v, 4.0, w };
    outputBuffer[8] = big[1][0] * 10.0 + big[2][1];
    outputBuffer[9] = big[0][1];
}
