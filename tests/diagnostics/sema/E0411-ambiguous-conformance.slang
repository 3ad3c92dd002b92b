// X conforms to IA and IB, and two blanket extensions each make such types IFoo: neither is more specific.
interface IA {};
interface IB {};
interface IFoo { int foo(); };
extension<T : IA> T : IFoo { int foo() { return 1; } };
extension<T : IB> T : IFoo { int foo() { return 2; } };
struct X : IA, IB {};
int call<T : IFoo>(T t) { return t.foo(); }
int use() {
    X x;
    return call(x);
}
