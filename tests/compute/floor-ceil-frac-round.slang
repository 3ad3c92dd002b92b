// floor, ceil, frac, round and trunc on positive and negative values (frac(x) = x - floor(x)).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = floor(2.75);
    outputBuffer[1] = floor(-2.25);
    outputBuffer[2] = ceil(2.25);
    outputBuffer[3] = ceil(-2.75);
    outputBuffer[4] = frac(3.25);
    outputBuffer[5] = frac(-1.25);
    outputBuffer[6] = round(2.25);
    outputBuffer[7] = round(-3.75);
    outputBuffer[8] = trunc(-4.75);
    outputBuffer[9] = floor(float2(1.5, -1.5)).y;
}
