// ByteAddressBuffer Load, Load2, Load3 and Load4 at byte offsets.
//TEST_INPUT:ubuffer(data=[1 2 3 4 5 6 7 8 9 10 11 12], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
ByteAddressBuffer inputBuffer;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint base = dispatchThreadID.x * 4;
    outputBuffer[0] = inputBuffer.Load(base + 8);
    uint2 two = inputBuffer.Load2(base + 16);
    outputBuffer[1] = two.x * 10 + two.y;
    uint3 three = inputBuffer.Load3(base + 4);
    outputBuffer[2] = three.x * 100 + three.y * 10 + three.z;
    uint4 four = inputBuffer.Load4(base + 32);
    outputBuffer[3] = four.x + four.y + four.z + four.w;
    outputBuffer[4] = asuint(asfloat(inputBuffer.Load(0)) * 0) + inputBuffer.Load(44);
    outputBuffer[5] = four.w - four.x;
}
