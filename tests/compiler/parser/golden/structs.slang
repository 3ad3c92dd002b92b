// Structs: fields (several declarators, arrays, initialisers, semantics, bit fields), methods, static members,
// constructors in both syntaxes, nested types and aliases, conformance lists, forward declarations, classes,
// and operator overloads.

struct Vertex
{
    float3 position : POSITION;
    float3 normal : NORMAL, tangent : TANGENT;
    float2 uv[2] : TEXCOORD0;
};

struct Counter : IComparable, IHashable
{
    static int instances;
    static const uint kLimit = 16;
    int value = 0;
    uint flags : 4;
    uint mode : 2;

    __init() { value = 0; }
    __init(int start) { value = start; }
    Counter(int start, int step) { value = start * step; }

    [mutating] void increment() { value++; }
    int get() { return value; }
    static Counter zero() { return Counter(0); }
    int comparesTo(This other) { return value - other.value; }

    struct Snapshot { int saved; }
    typedef int Value;
    typealias Pair = vector<int, 2>;
}

struct Forward;
class Handle { int id; }

Counter operator+(Counter a, Counter b) { return Counter(a.value + b.value); }
bool operator==(Counter a, Counter b) { return a.value == b.value; }

struct Functor
{
    int operator()(float v) { return int(v); }
}
