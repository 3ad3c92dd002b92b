// An associated type with a bound, satisfied by a typedef and by a typealias; generic code uses T.Item.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IItem { int value(); };
interface IContainer {
    associatedtype Item : IItem;
    Item at(int index);
};

struct Coin : IItem {
    int cents;
    int value() { return cents; }
};
struct Note : IItem {
    int dollars;
    int value() { return dollars * 100; }
};

struct Purse : IContainer {
    typedef Coin Item;
    Coin at(int index) { Coin c; c.cents = (index + 1) * 5; return c; }
};
struct Wallet : IContainer {
    typealias Item = Note;
    Note at(int index) { Note n; n.dollars = index + 1; return n; }
};

int total<C : IContainer>(C container, int count) {
    int sum = 0;
    for (int i = 0; i < count; ++i) {
        C.Item item = container.at(i);
        sum += item.value();
    }
    return sum;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Purse p;
    Wallet w;
    outputBuffer[0] = total(p, 3);
    outputBuffer[1] = total(w, 2);
    Purse.Item direct = p.at(9);
    outputBuffer[2] = direct.cents;
}
