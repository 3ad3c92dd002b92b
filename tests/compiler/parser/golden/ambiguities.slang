// The places where types and expressions look alike, resolved as Slang resolves them: `T x;` and `A<B> c;`
// are declarations, `a < b;` an expression; `f<T>(x)` a generic call but `y = a < b > c` two comparisons
// (while the statement `a < b > c;` declares c, as in Slang and C#); `(T)x` a cast but `(a) - b` a
// subtraction; `>>` closes two argument lists, but `i < n >> 1` shifts.

void ambiguities()
{
    T x;
    A<B> c;
    a < b;
    a < b > c;
    M.Pattern pattern;
    ns::Type scoped;
    a.b = c;
    ns::f(1);
    LightArray<PointLight, 4> lights;
    ParameterBlock<Material<T>> block;
    Outer<Inner<Leaf<float>>> deep;
    y = f<T>(x);
    y = g<vector<float, 2>>(x);
    y = a < b && c > d;
    y = a < b > c;
    y = i < n >> 1;
    y = LightArray<PointLight, 4>::kCapacity;
    y = (T)x;
    y = (a) - b;
    y = (a)-b;
    y = (T) -b;
    y = (f)(x);
    float3(1, 2, 3);
    T[4] suffixArray;
    float3 declaratorArray[4];
    declaratorArray[1] = 0;
    This self;
    x++;
}
