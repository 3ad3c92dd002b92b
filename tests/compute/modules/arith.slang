// A module imported by tests/compute/import-module.slang: a struct, an interface and a generic function.
interface IUnary {
    int apply(int x);
};

struct AddN : IUnary {
    int n;
    int apply(int x) { return x + n; }
};

int applyTwice<F : IUnary>(F f, int x) { return f.apply(f.apply(x)); }

int cube(int x) { return x * x * x; }
