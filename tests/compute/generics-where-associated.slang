// A where clause on an associated type (`where T.Item : IPrice`) makes the bound's methods usable on it.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IPrice { int price(); };
interface IShop {
    associatedtype Item;
    Item sell(int n);
};
struct Bread : IPrice {
    int loaves;
    int price() { return loaves * 3; }
};
struct Bakery : IShop {
    typealias Item = Bread;
    Bread sell(int n) { Bread b; b.loaves = n; return b; }
};

int revenue<S : IShop>(S shop, int n) where S.Item : IPrice {
    S.Item item = shop.sell(n);
    return item.price();
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Bakery b;
    outputBuffer[0] = revenue(b, 4);
    outputBuffer[1] = revenue<Bakery>(b, 11);
}
