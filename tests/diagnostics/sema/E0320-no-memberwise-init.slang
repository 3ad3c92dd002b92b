// A derived struct without constructors whose base declares one has no memberwise initializer.
struct Base { int x; __init(int v) { x = v; } };
struct Derived : Base { int y; };
int make() {
    Derived d = { 1, 2 };
    return d.y;
}
