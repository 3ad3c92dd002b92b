// An associated type and the methods using it provided by an extension that adds the conformance.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IValue { int get(); };
interface IProducer {
    associatedtype Output : IValue;
    Output produce(int seed);
};

struct Number : IValue {
    int n;
    int get() { return n; }
};
struct Factory { int bias; };

extension Factory : IProducer {
    typealias Output = Number;
    Number produce(int seed) { Number r; r.n = seed * 2 + bias; return r; }
};

int run<P : IProducer>(P p, int seed) {
    P.Output o = p.produce(seed);
    return o.get();
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Factory f;
    f.bias = 3;
    outputBuffer[0] = run(f, 10);
    Factory.Output direct = f.produce(1);
    outputBuffer[1] = direct.n;
}
