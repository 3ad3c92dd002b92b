// Constructors declared in an extension of the struct: called by `S(args)`, `{args}` and `S s;`.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Vec { int x; int y; };
extension Vec {
    __init(int v) { x = v; y = v * 2; }
    __init() { x = 6; y = 7; }
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Vec a = Vec(2);
    Vec b = { 3 };
    Vec c;
    outputBuffer[0] = a.x * 10 + a.y;
    outputBuffer[1] = b.x * 10 + b.y;
    outputBuffer[2] = c.x * 10 + c.y;
}
