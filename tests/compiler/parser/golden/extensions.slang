// Extensions: of a struct with new conformances and members, of an interface (with a default
// implementation), with several conformances, and generic extensions in both syntaxes.

extension MyObject : IBar
{
    float bar() { return 1.0f; }
}

extension MyObject : IBar, IBar2
{
    float bar2() { return 2.0f; }
}

extension IFoo
{
    int bar() { return 0; }
}

extension IBxDF : IAcceptQuadLight {}

extension<T : IFoo> Array<T, 4> : IBar
{
    T first() { return arrayContent[0]; }
}

__generic<T : IArithmetic>
extension T : IAddable where T : IComparable
{
    T add(T other) { return this + other; }
}
