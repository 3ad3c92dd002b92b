// Functions with empty bodies (`{}`, `{ }`, only a `;`): called for nothing, with out parameters left to
// their callers' values, and as methods.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

void nothing() {}
void alsoNothing(inout int x) { }
void onlyEmpty(int x) { ; }
struct Counter {
    int n;
    void reset() {}
    [mutating] void bump() { n++; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int x = 5;
    nothing();
    alsoNothing(x);
    onlyEmpty(x);
    Counter c = { 1 };
    c.reset();
    c.bump();
    outputBuffer[0] = x;
    outputBuffer[1] = c.n;
    outputBuffer[2] = 7;
}
