// IRangedValue: T.maxValue and T.minValue on a generic T, and on the builtin types by name.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

T top<T : IRangedValue>() { return T.maxValue; }
T bottom<T : IRangedValue>() { return T.minValue; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = top<int>();
    outputBuffer[1] = bottom<int>();
    outputBuffer[2] = top<uint>();
    outputBuffer[3] = bottom<uint>();
    outputBuffer[4] = asuint(top<float>());
    outputBuffer[5] = asuint(bottom<float>());
    outputBuffer[6] = int.maxValue - 5;
    outputBuffer[7] = uint.maxValue;
}
