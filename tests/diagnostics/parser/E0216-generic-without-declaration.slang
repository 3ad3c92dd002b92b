// E0216: '__generic<...>' must be followed by a declaration that can be generic.
__generic<T : IFoo>
static const int kCount = 4;
