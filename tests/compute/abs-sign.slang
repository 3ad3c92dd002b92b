// abs and sign on floats and ints, including zero and negative values.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = abs(-17);
    outputBuffer[1] = abs(17);
    outputBuffer[2] = asint(abs(-2.5));
    outputBuffer[3] = sign(-3.5);
    outputBuffer[4] = sign(0.0);
    outputBuffer[5] = sign(42.0);
    outputBuffer[6] = sign(-8);
    int3 s = sign(int3(5, 0, -5));
    outputBuffer[7] = s.x * 100 + s.y * 10 + s.z;
}
