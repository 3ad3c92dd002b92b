// Regression: `S s;` runs S's no-argument __init (it used to leave s uninitialized), and the overloads of
// __init are picked by their arguments.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Counter {
    int a;
    int b;
    __init() { a = 10; b = 20; }
    __init(int x) { a = x; b = x * 2; }
    __init(int x, int y) { a = x; b = y; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Counter c;
    Counter d = Counter(4);
    Counter e = Counter(5, 6);
    outputBuffer[0] = c.a;
    outputBuffer[1] = c.b;
    outputBuffer[2] = d.b;
    outputBuffer[3] = e.a * 10 + e.b;
    c.a += 1;
    Counter f;
    outputBuffer[4] = c.a + f.a;
}
