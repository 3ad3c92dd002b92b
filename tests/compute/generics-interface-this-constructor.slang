// Requirements that return `This`: a constructor-like static `create` and an instance `next`, used by
// generic code to make and step values of the conforming type.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IIterator {
    static This create(int start);
    This next();
    int value();
};
struct Linear : IIterator {
    int at;
    static Linear create(int start) { Linear l; l.at = start; return l; }
    Linear next() { Linear l; l.at = at + 1; return l; }
    int value() { return at; }
};
struct Doubling : IIterator {
    int at;
    static Doubling create(int start) { Doubling d; d.at = start; return d; }
    Doubling next() { Doubling d; d.at = at * 2; return d; }
    int value() { return at; }
};

int sumOf<I : IIterator>(int start, int count) {
    I it = I.create(start);
    int s = 0;
    for (int k = 0; k < count; ++k) {
        s += it.value();
        it = it.next();
    }
    return s;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = sumOf<Linear>(1, 4);
    outputBuffer[1] = sumOf<Doubling>(1, 5);
    outputBuffer[2] = Doubling.create(3).next().next().value();
}
