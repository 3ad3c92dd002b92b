// Expressions: precedence and associativity of every binary operator, assignment and compound assignment,
// the conditional operator, prefix and postfix operators, casts, calls and constructor calls, members and
// swizzles, scoped names, indexing, generic applications, `this`, literals of every kind, initialiser lists.

void expressions()
{
    x = a + b * c - d / e % f;
    x = a << 1 + b >> 2;
    x = a < b == c >= d != e <= f > g;
    x = a & b ^ c | d && e || f;
    x = a || b ? c : d ? e : f;
    x = y = z += 1;
    x -= 1; x *= 2; x /= 3; x %= 4; x <<= 5; x >>= 6; x &= 7; x |= 8; x ^= 9;
    x = -a + +b - !c * ~d;
    x = ++a + b++ - --c - d--;
    x = (a + b) * (c - d);
    x = (float)i + (float3)v + (uint)-1 + (T)t + (vector<float, 2>)w + (int)(f);
    x = float3(1, 2, 3) + float4x4(m)[0].xyz;
    x = v.xyz * v.zyx + v.x;
    x = tex.Sample(samp, uv).rgb;
    x = Mode::Fast + ns::inner::value;
    x = arr[i][j + 1];
    x = reinterpret<float4>(v) + f<T, 4>(x);
    x = this.value + This.kConstant;
    x = 42 + 0x2Au + 052 + 7ul + 1.5 + 2.0f + .5h + 1e-3 + 3.0l + 1f;
    b = true || false;
    s = "a" "b";
    x = { 1, { 2, 3 } };
    x = (a, b);
    f();
}
