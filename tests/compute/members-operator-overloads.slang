// Overload resolution among several operator functions of one spelling (by operand types and conversions),
// beside the builtin operators of the same spelling.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Meters { float v; };
struct Feet { float v; };
Meters m(float v) { Meters r; r.v = v; return r; }
Meters operator+(Meters a, Meters b) { return m(a.v + b.v); }
Meters operator+(Meters a, Feet b) { return m(a.v + b.v * 0.25); }
Meters operator+(Meters a, float b) { return m(a.v + b * 100.0); }
Meters operator+(Meters a, int b) { return m(a.v + float(b) * 1000.0); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Meters a = m(2.0);
    Feet f;
    f.v = 8.0;
    outputBuffer[0] = int((a + a).v);
    outputBuffer[1] = int((a + f).v);
    outputBuffer[2] = int((a + 0.5).v);
    outputBuffer[3] = int((a + 3).v);
    outputBuffer[4] = int((a + f + a + 1).v);
    float x = 1.5;
    outputBuffer[5] = int(x + x * 2.0);
}
