// `as` on interface-typed values and Optional<T> (Slang's user guide, "`is` and `as` Operator"): `v as T`
// holds v's value when v's concrete type is T and is `none` otherwise; hasValue, value, comparisons with
// `none`, an Optional parameter and result, and `none` and a T converted to an Optional.
//TEST_INPUT:ubuffer(data=[1 0 2 1], stride=4):name=kinds
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> kinds;
RWStructuredBuffer<int> outputBuffer;

interface IItem { int price(); };
struct Apple : IItem { int weight; int price() { return weight * 2; } };
struct Pear : IItem { float size; bool ripe; int price() { return ripe ? int(size) : 1; } };
struct Plum : IItem { int3 seeds; int price() { return seeds.x + seeds.y + seeds.z; } };

IItem make(int k) {
    if (k == 0) { Apple a; a.weight = 7; return a; }
    if (k == 1) { Pear p; p.size = 12.0; p.ripe = true; return p; }
    Plum q;
    q.seeds = int3(1, 2, 3);
    return q;
}

Optional<Pear> findPear(IItem item) { return item as Pear; }

int weightOr(Optional<Apple> a, int fallback) { return a.hasValue ? a.value.weight : fallback; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    for (int i = 0; i < 4; ++i) {
        IItem item = make(kinds[i]);
        Optional<Pear> pear = findPear(item);
        outputBuffer[i] = pear.hasValue ? int(pear.value.size) * 10 + (pear.value.ripe ? 1 : 0) : -1;
        outputBuffer[4 + i] = weightOr(item as Apple, -2);
        Optional<Plum> plum = item as Plum;
        outputBuffer[8 + i] = plum != none ? plum.value.seeds.z * 100 + plum.value.price() : (none == plum ? -3 : -4);
    }
    Apple green;
    green.weight = 9;
    Optional<Apple> some = green;
    Optional<Apple> nothing = none;
    outputBuffer[12] = weightOr(some, 0);
    outputBuffer[13] = weightOr(nothing, 5);
}
