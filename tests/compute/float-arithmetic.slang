// Float + - * / and unary minus on values whose results are exact in binary32.
//TEST_INPUT:ubuffer(data=[1.5 -2.25 8.0 0.5], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<float> inputBuffer;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float a = inputBuffer[0], b = inputBuffer[1], c = inputBuffer[2], d = inputBuffer[3];
    outputBuffer[0] = a + b;
    outputBuffer[1] = a - c;
    outputBuffer[2] = b * c;
    outputBuffer[3] = c / d;
    outputBuffer[4] = -a * d + c;
    outputBuffer[5] = (a + b) * (c - d) / 2.0;
}
