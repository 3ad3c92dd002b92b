// Interfaces and generics: requirements (methods, static methods, constants, initialisers, associated types,
// generic methods), inheritance, generic parameters in both syntaxes, value parameters in both syntaxes,
// defaults, multiple bounds and where clauses, `This`.

interface IIterator
{
    This next();
}

interface IFloatContainer : ICountable, IIndexable
{
    associatedtype Iterator : IIterator;
    associatedtype Element : IArithmetic & IComparable;
    uint getCount();
    Iterator begin();
    float getElementAt(Iterator iter);
    static const int kCapacity;
    static This create();
    __init(int a, int b);
    int compute<T : IBar>(T val);
}

struct Array<T, let N : int>
{
    T arrayContent[N];
}

struct Vertex<bool hasNormal, bool hasColor = false> : IVertex
{
    float3 position;
}

__generic<T : IFoo, let N : int = 4>
struct Buffer
{
    T items[N];
}

T pick<T : IArithmetic & IComparable>(T a, T b)
{
    return a < b ? a : b;
}

__generic<T : IFloat>
T twice(T x) { return x + x; }

void process<C : IFloatContainer>(C container) where C.Element : IComparable
{
    for (C.Iterator it = container.begin(); it != container.end(); it = it.next())
        use(container.getElementAt(it));
}

struct DescriptorHandle<T> where T : IOpaqueDescriptor, ICopyable {}

void g1<let n : int>() {}
void g2<let e : MyEnum>() {}
void g3<uint N, typename U>() {}

void test()
{
    MyType obj;
    int a = myGenericMethod<MyType>(obj);
    int b = myGenericMethod(obj);
    static const int result = GetValuePlus1<MyObject2>.value;
    T.compute(5);
}
