// Signed integer arithmetic: + - * / with positive and negative operands (division truncates toward zero).
//TEST_INPUT:ubuffer(data=[7 -7 100 -3], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<int> inputBuffer;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a = inputBuffer[0];
    int b = inputBuffer[1];
    int c = inputBuffer[2];
    int d = inputBuffer[3];
    outputBuffer[0] = a + b;
    outputBuffer[1] = a - c;
    outputBuffer[2] = a * d;
    outputBuffer[3] = c / a;
    outputBuffer[4] = c / d;
    outputBuffer[5] = b / 2;
    outputBuffer[6] = -c;
    outputBuffer[7] = c % a;
}
