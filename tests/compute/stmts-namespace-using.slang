// `using namespace N;` makes N's names visible unqualified; qualified names still work beside them.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

namespace Colors {
    static const int kRed = 3;
    struct Pair { int a; int b; };
    int mix(int a, int b) { return a * 16 + b; }
    namespace Deep { int depth() { return 42; } }
}

using namespace Colors;
using namespace Colors::Deep;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Pair p = { kRed, 5 };
    outputBuffer[0] = mix(p.a, p.b);
    outputBuffer[1] = Colors::mix(1, 2);
    outputBuffer[2] = depth();
    outputBuffer[3] = Colors::Deep::depth() + kRed;
}
