// Explicit conversions: float to int truncates toward zero, to uint of a positive value, int to float,
// a negative int reinterpreted as uint by a cast (modulo 2^32), bool to int and back.
//TEST_INPUT:ubuffer(data=[2.75 -2.75 3000000000.0 -5], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<uint> inputBuffer;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float a = asfloat(inputBuffer[0]);
    float b = asfloat(inputBuffer[1]);
    float big = asfloat(inputBuffer[2]);
    int n = int(inputBuffer[3]);
    outputBuffer[0] = uint(int(a));
    outputBuffer[1] = uint(int(b));
    outputBuffer[2] = uint(big);
    outputBuffer[3] = asuint(float(n));
    outputBuffer[4] = uint(n);
    outputBuffer[5] = uint(int(a > 1.0)) + uint(int(b > 1.0)) * 2;
    bool nonzero = bool(n);
    outputBuffer[6] = nonzero ? 11 : 22;
    outputBuffer[7] = asuint(float(uint(7)) / 2.0);
}
