// Modern declarations: `var s : S;` and `let` with constructors and memberwise initialization.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Tally {
    int n;
    __init() { n = 12; }
    __init(int v) { n = v; }
};
struct Flat { int a; int b = 3; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    var t : Tally = Tally(2);
    let u = Tally(7);
    var f : Flat = { 5 };
    outputBuffer[0] = t.n + u.n;
    outputBuffer[1] = f.a * 10 + f.b;
    let g = Flat(1, 2);
    outputBuffer[2] = g.a * 10 + g.b;
}
