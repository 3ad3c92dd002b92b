// A subscript requirement of an interface, used through a generic parameter.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IIndexable {
    __subscript(int i) -> int { get; set; }
    int count();
}

struct Evens : IIndexable {
    int values[3];
    __subscript(int i) -> int {
        get { return values[i] * 2; }
        set { values[i] = newValue / 2; }
    }
    int count() { return 3; }
};

int sumAndBump<T : IIndexable>(inout T t) {
    int s = 0;
    for (int i = 0; i < t.count(); i++) {
        s += t[i];
        t[i] = t[i] + 4;
    }
    return s;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Evens e;
    e.values[0] = 1;
    e.values[1] = 2;
    e.values[2] = 3;
    outputBuffer[0] = sumAndBump(e);
    outputBuffer[1] = e.values[0];
    outputBuffer[2] = e.values[2];
    outputBuffer[3] = sumAndBump(e);
}
