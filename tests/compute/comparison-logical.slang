// Comparisons, logical operators and the conditional operator, each producing 0 or 1 (or a choice).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    bool lt = i < 3;
    bool ge = i >= 5;
    bool eq = i == 4;
    bool ne = i != 0;
    int bits = (lt ? 1 : 0) | (ge ? 2 : 0) | (eq ? 4 : 0) | (ne ? 8 : 0);
    bits |= (lt && ne) ? 16 : 0;
    bits |= (eq || ge) ? 32 : 0;
    bits |= !lt ? 64 : 0;
    outputBuffer[i] = bits;
}
