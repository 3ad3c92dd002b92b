// Enums stored in structs, arrays and buffers: a buffer of enum values read and written, enum fields.
//TEST_INPUT:ubuffer(data=[2 0 1 2], stride=4):name=modes
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
enum class Mode : uint { Off, Half, Full };
StructuredBuffer<Mode> modes;
RWStructuredBuffer<Mode> outputBuffer;

struct Light { Mode mode; int power; };

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    Light l = { modes[i], 10 };
    Mode table[3] = { Mode::Full, Mode::Off, Mode::Half };  // Off -> Full, Half -> Off, Full -> Half
    Mode next = table[uint(l.mode)];
    outputBuffer[i] = i == 3 ? Mode(uint(next) + 4u) : next;
}
