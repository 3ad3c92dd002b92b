// A property with get and set (the implicit newValue): reads call the getter, assignments the setter.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

struct Packed {
    uint flag;
    property uint highBits {
        get { return flag >> 16; }
        set { flag = (flag & 0xFFFF) + (newValue << 16); }
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Packed p;
    p.flag = 0x00030011;
    outputBuffer[0] = p.highBits;
    p.highBits = 0x2A;
    outputBuffer[1] = p.flag;
    outputBuffer[2] = p.highBits + 1;
    p.highBits = p.highBits * 2;
    outputBuffer[3] = p.flag;
}
