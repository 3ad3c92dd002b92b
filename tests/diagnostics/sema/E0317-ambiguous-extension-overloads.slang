// Two blanket extensions add the same method to every IFoo type: neither ranks above the other.
interface IFoo { int foo(); };
interface IBar { int bar(); };
struct X : IFoo, IBar {
    int foo() { return 1; }
    int bar() { return 2; }
};
extension<T : IFoo> T { int twice() { return 2; } };
extension<T : IBar> T { int twice() { return 3; } };
int use() {
    X x;
    return x.twice();
}
