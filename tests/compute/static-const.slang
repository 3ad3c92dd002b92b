// Global static const scalars and arrays (a lookup table), and a static const computed from another.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

static const int kBase = 7;
static const int kDerived = kBase * 3 + 1;
static const int kTable[4] = { 11, 22, 33, 44 };
static const float kHalf = 0.5;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = kTable[3 - i] + kDerived * int(i) + int(kHalf * 4.0);
}
