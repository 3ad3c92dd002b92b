// Slang's other member forms: properties (both syntaxes, accessor requirements, explicit setter
// parameters, attributes on accessors), subscripts, and the `is` / `as` operators.

struct MyType
{
    uint flag;

    property uint highBits
    {
        get { return flag >> 16; }
        set { flag = (flag & 0xFF) + (newValue << 16); }
    }

    property lowBits : uint
    {
        get { return flag & 0xFFFF; }
        [mutating] set(uint x) { flag = (flag & 0xFFFF0000) | x; }
    }

    int val[12];
    __subscript(int x, int y) -> int
    {
        get { return val[x * 3 + y]; }
        set { val[x * 3 + y] = newValue; }
    }
}

interface IVertex
{
    property float3 position { get; }
    property Optional<float3> normal { get; set; }
    __subscript(uint i) -> float;
}

void test(IFoo foo)
{
    bool t = foo is MyImpl;
    Optional<MyImpl> optV = foo as MyImpl;
    if (t == (optV != none) && foo is Pair<int, float>)
        printf("success");
    int property = 3;
}
