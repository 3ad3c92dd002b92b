// The HLSL lighting helpers dst(a, b) = (1, a.y*b.y, a.z, b.w) and lit(n.l, n.h, m).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 d = dst(float4(9, 2, 3, 9), float4(9, 5, 9, 7));
    outputBuffer[0] = int(d.x * 1000 + d.y * 100 + d.z * 10 + d.w);
    float4 l = lit(0.5, 0.5, 2.0);
    outputBuffer[1] = int(l.x * 1000);
    outputBuffer[2] = int(l.y * 1000);
    outputBuffer[3] = int(l.z * 1000);
    outputBuffer[4] = int(l.w * 1000);
    float4 back = lit(-0.5, 0.5, 2.0);
    outputBuffer[5] = int(back.y * 1000 + back.z * 100);
    float4 away = lit(0.5, -0.25, 3.0);
    outputBuffer[6] = int(away.y * 1000 + away.z * 100);
    outputBuffer[7] = int(lit(1.0, 0.5, 3.0).z * 1000);
}
