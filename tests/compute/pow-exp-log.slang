// pow, exp and log, rounded to thousandths so every driver's accuracy gives the same integers.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = uint(round(pow(2.0, 10.0)));
    outputBuffer[1] = uint(round(pow(9.0, 0.5) * 1000));
    outputBuffer[2] = uint(round(exp(1.0) * 1000));
    outputBuffer[3] = uint(round(log(10.0) * 1000));
    outputBuffer[4] = uint(round(exp(log(5.0)) * 1000));
    float3 p = pow(float3(2, 3, 4), float3(2, 2, 0.5));
    outputBuffer[5] = uint(round(p.x + p.y * 10 + p.z * 100));
}
