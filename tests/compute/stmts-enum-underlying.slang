// Explicit underlying types: an enum is stored and computed as its tag type. A uint enum keeps values past
// 2^31 (converted to float and compared unsigned), an int enum keeps negative ones, a bool enum is false/true.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

enum class Big : uint { Small = 1, Large = 0x80000000, Max = 0xFFFFFFFF };
enum class Signed : int { Neg = -5, Zero = 0, Pos = 5 };
enum Toggle : bool { Disabled, Enabled };

uint pick(Big b) {
    switch (b) {
        case Big::Small: return 1u;
        case Big::Large: return 2u;
        default: return 3u;
    }
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = uint(Big::Max);
    outputBuffer[1] = Big::Large > Big::Small ? 1u : 0u;  // unsigned order
    outputBuffer[2] = uint(float(Big::Large) / 65536.0);  // 2^31 as a float, not -2^31
    outputBuffer[3] = pick(Big(0x80000000u)) * 10 + pick(Big::Max);
    outputBuffer[4] = uint(int(Signed::Neg) + 100);
    outputBuffer[5] = Signed::Neg < Signed::Zero ? 1u : 0u;
    Toggle t = Enabled;
    outputBuffer[6] = t == Toggle::Enabled ? 7u : 8u;
    outputBuffer[7] = uint(Toggle::Disabled) * 10 + uint(Enabled);
    Big fromShift = Big(1u << 31);
    outputBuffer[8] = fromShift == Big::Large ? 1u : 0u;
    outputBuffer[9] = uint(Big::Max) - uint(Big::Large);
}
