// exp2 and log2 at exact powers of two, and log10 rounded.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(round(exp2(5.0)));
    outputBuffer[1] = int(round(exp2(-2.0) * 1000));
    outputBuffer[2] = int(round(log2(1024.0)));
    outputBuffer[3] = int(round(log2(0.125)));
    outputBuffer[4] = int(round(log10(1000.0) * 100));
}
