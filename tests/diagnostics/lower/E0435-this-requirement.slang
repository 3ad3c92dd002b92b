// A requirement whose signature uses `This` (or an associated type) cannot be called on an interface-typed
// value: the concrete type of its argument is not known.
interface IComparable { int compareTo(This other); };
struct Num : IComparable {
    int v;
    int compareTo(Num other) { return v - other.v; }
};

int compareBoxed(IComparable a, Num b) { return a.compareTo(b); }
