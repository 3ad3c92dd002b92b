// sqrt, rsqrt and rcp, rounded to thousandths (rsqrt and rcp may be approximate on a driver).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = uint(round(sqrt(144.0)));
    outputBuffer[1] = uint(round(sqrt(2.0) * 1000));
    outputBuffer[2] = uint(round(rsqrt(16.0) * 1000));
    outputBuffer[3] = uint(round(rcp(8.0) * 1000));
    float2 s = sqrt(float2(9, 25));
    outputBuffer[4] = uint(round(s.x * 10 + s.y));
}
