// A generic interface ISource<T>, implemented for two different T, used through a bound ISource<int>.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface ISource<T> {
    T fetch(int index);
};
struct Squares : ISource<int> {
    int fetch(int index) { return index * index; }
};
struct Halves : ISource<float> {
    float fetch(int index) { return float(index) * 0.5; }
};

int sumOf<S : ISource<int> >(S source, int count) {
    int s = 0;
    for (int i = 0; i < count; ++i) s += source.fetch(i);
    return s;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Squares sq;
    Halves h;
    outputBuffer[0] = sumOf(sq, 4);
    outputBuffer[1] = int(h.fetch(9) * 2);
    outputBuffer[2] = sq.fetch(12);
}
