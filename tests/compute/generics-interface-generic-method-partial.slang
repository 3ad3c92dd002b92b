// A generic requirement called through a bound with its first generic argument explicit and the second
// inferred (`op.apply<Two>(x)`), and with both explicit.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IWeight { static int weight(); };
struct Two : IWeight { static int weight() { return 2; } };
struct Nine : IWeight { static int weight() { return 9; } };

interface IOp { int apply<W : IWeight, U : IWeight>(U u); };
struct Op : IOp {
    int base;
    int apply<W : IWeight, U : IWeight>(U u) { return base + W.weight() * 10 + U.weight(); }
};

int use<O : IOp>(O o) {
    Nine nine;
    Two two;
    return o.apply<Two>(nine) * 1000 + o.apply<Nine, Two>(two);
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Op o;
    o.base = 100;
    outputBuffer[0] = use(o);
    Two two;
    outputBuffer[1] = o.apply<Nine>(two);
}
