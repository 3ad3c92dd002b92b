// An extension adds a conformance to a struct that declared none, so it can be used where the interface is bound.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IPriced { int price(); };

struct Apple { int weight; };

extension Apple : IPriced {
    int price() { return weight * 3; }
};

int totalPrice<T : IPriced>(T a, T b) { return a.price() + b.price(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Apple a = { 10 };
    Apple b = { 4 };
    outputBuffer[0] = totalPrice(a, b);
    outputBuffer[1] = a.price();
}
