// Associated types with bounds of their own: generic code calls the bound's methods on values of T.Elem and
// reaches an associated type of an associated type (T.Elem.Unit).
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IUnit { int scale(); };
interface IElement {
    associatedtype Unit : IUnit;
    int amount();
    Unit unit();
};
interface IBag {
    associatedtype Elem : IElement;
    Elem get(int i);
};

struct Gram : IUnit { int scale() { return 1; } };
struct Kilo : IUnit { int scale() { return 1000; } };
struct Apple : IElement {
    typealias Unit = Gram;
    int amount() { return 150; }
    Gram unit() { Gram g; return g; }
};
struct Sack : IElement {
    typedef Kilo Unit;
    int n;
    int amount() { return n; }
    Kilo unit() { Kilo k; return k; }
};
struct AppleBag : IBag {
    typealias Elem = Apple;
    Apple get(int i) { Apple a; return a; }
};
struct SackBag : IBag {
    typealias Elem = Sack;
    Sack get(int i) { Sack s; s.n = i + 1; return s; }
};

int weigh<B : IBag>(B bag, int count) {
    int total = 0;
    for (int i = 0; i < count; ++i) {
        B.Elem e = bag.get(i);
        B.Elem.Unit u = e.unit();
        total += e.amount() * u.scale();
    }
    return total;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    AppleBag a;
    SackBag s;
    outputBuffer[0] = weigh(a, 3);
    outputBuffer[1] = weigh(s, 3);
    outputBuffer[2] = s.get(4).unit().scale() + s.get(4).amount();
}
