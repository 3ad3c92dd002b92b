// IInteger on integer vectors (uint2, int3): bit operators and shifts of a generic T specialized to vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

T pack<T : IInteger>(T hi, T lo) { return (hi << T(8)) | (lo & T(0xFF)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint2 a = pack(uint2(1, 2), uint2(0x1FF, 3));
    outputBuffer[0] = a.x;
    outputBuffer[1] = a.y;
    int3 b = pack(int3(-1, 0, 5), int3(7, 0x100, 255));
    outputBuffer[2] = uint(b.x);
    outputBuffer[3] = uint(b.y);
    outputBuffer[4] = uint(b.z);
    outputBuffer[5] = pack(3u, 4u);
    outputBuffer[6] = uint(pack(-2, 1));
    outputBuffer[7] = pack(uint2(0, 0), uint2(9, 9)).y;
}
