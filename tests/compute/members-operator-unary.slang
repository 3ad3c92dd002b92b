// Unary operator overloads: -, +, ! and ~ on a struct (one parameter, free or instance with none).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Bits {
    uint v;
    Bits operator~() { Bits b; b.v = ~v & 0xFF; return b; }
};
Bits operator-(Bits a) { Bits b; b.v = (256 - a.v) & 0xFF; return b; }
Bits operator+(Bits a) { Bits b; b.v = a.v + 1000; return b; }
bool operator!(Bits a) { return a.v == 0; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Bits x;
    x.v = 0x0F;
    outputBuffer[0] = (~x).v;
    outputBuffer[1] = (-x).v;
    outputBuffer[2] = (+x).v;
    Bits zero;
    zero.v = 0;
    outputBuffer[3] = (!x ? 1 : 0) + (!zero ? 10 : 0);
    outputBuffer[4] = (-(~x)).v;
}
