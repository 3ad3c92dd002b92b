// Explicit generic arguments where they cannot be inferred (only the return type uses T), and __generic syntax.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IDefault {
    static This make();
    int value();
};
struct Seven : IDefault {
    int v;
    static Seven make() { Seven s; s.v = 7; return s; }
    int value() { return v; }
};
struct Eleven : IDefault {
    int v;
    static Eleven make() { Eleven e; e.v = 11; return e; }
    int value() { return v; }
};

T create<T : IDefault>() { return T.make(); }

__generic<T : IDefault>
int valueOfNew() { return T.make().value(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = create<Seven>().value();
    outputBuffer[1] = create<Eleven>().v;
    outputBuffer[2] = valueOfNew<Seven>() * valueOfNew<Eleven>();
}
