// Several where clauses on a function and on a struct, and one where clause with a comma list of bounds.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IFoo { int foo(); };
interface IBar { int bar(); };
struct A : IFoo, IBar {
    int foo() { return 1; }
    int bar() { return 2; }
};
struct B : IBar { int bar() { return 30; } };

int both<T, U>(T t, U u)
    where T : IFoo
    where T : IBar
    where U : IBar
{
    return t.foo() + t.bar() * 10 + u.bar() * 100;
}

int commas<T>(T t) where T : IFoo, IBar { return t.foo() * 7 + t.bar(); }

struct Holder<T, U> where T : IFoo, IBar where U : IBar {
    T t;
    U u;
    int total() { return t.foo() + t.bar() + u.bar(); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    A a;
    B b;
    outputBuffer[0] = both(a, b);
    outputBuffer[1] = commas(a);
    Holder<A, B> h;
    outputBuffer[2] = h.total();
}
