"""Models of the generics-*.slang programs: interfaces, generics and extensions (issue 12 items 4-6).

Each case restates in Python what the shader computes, from the program's own logic, never from Facet's output.
"""


# ---- interfaces -------------------------------------------------------------------------------------------

def case_generics_interface_default_method():
    # Triangle: sides 3, default perimeter sides*side, default describe 100+sides.
    # Square: sides 4, override perimeter side*4+1, default describe.
    tri_perim = lambda side: 3 * side
    sq_perim = lambda side: side * 4 + 1
    measure = lambda perim, sides, side: perim(side) * 1000 + (100 + sides)
    return ints([measure(tri_perim, 3, 5), measure(sq_perim, 4, 5), tri_perim(7), 100 + 4, sq_perim(2)])


def case_generics_interface_static_const():
    two, seven = 2, 7
    return ints([10 * two, 3 * seven, (seven + 1) * 10 + (two + 1)])


def case_generics_interface_static_method():
    def run(start, step, at, steps):
        return start(at) + steps * step
    by_one = (lambda at: at, 1)
    by_ten = (lambda at: at * 10, 10)
    return ints([run(by_one[0], by_one[1], 5, 3), run(by_ten[0], by_ten[1], 5, 3),
                 by_ten[0](2) + by_ten[1], by_one[0](9)])


def case_generics_interface_init():
    # make<T>(a, b) = T(a, b).combined() * 100 + T().combined()
    sum_comb = lambda x, y: x + y
    dig_comb = lambda x, y: x * 10 + y
    return ints([sum_comb(3, 4) * 100 + sum_comb(1, 2), dig_comb(3, 4) * 100 + dig_comb(9, 9),
                 sum_comb(1, 2), dig_comb(9, 9)])


def case_generics_interface_this_constructor():
    def sum_of(start, step, count):
        s, at = 0, start
        for _ in range(count):
            s += at
            at = step(at)
        return s
    return ints([sum_of(1, lambda a: a + 1, 4), sum_of(1, lambda a: a * 2, 5), 3 * 2 * 2])


def case_generics_interface_generic_method():
    two, three = 2, 3
    add = lambda base, u, x: base + u * x
    mul = lambda u, x: u * x * 10
    use_add = lambda x: add(1, two, x) * 100 + add(1, three, x)
    use_mul = lambda x: mul(two, x) * 100 + mul(three, x)
    return ints([use_add(2), use_mul(1), add(1, three, 5), mul(three, 2)])


def case_generics_method_partial_explicit():
    light, heavy = 2, 7
    weigh = lambda base, w, t: base + w * 10 + t
    return ints([weigh(10, heavy, light), weigh(10, light, heavy), (1 + 2 + 3) * heavy, weigh(1, light, light)])


def case_generics_generic_interface_two():
    scale_int = lambda x: x * 3
    scale_float = lambda x: x * 0.5
    return ints([scale_int(5), int(scale_float(9.0) * 10.0), scale_int(7), int(scale_float(3.0) * 2.0)])


def case_generics_interface_conjunction():
    a, b = 3, 30          # Both with v = 3
    oa, ob = 4, 5         # Other
    return ints([a + b, a * b, (oa + ob) * 100 + oa * ob])


def case_generics_associated_type_bounds():
    apple = 150 * 1       # Apple: amount 150, unit Gram (scale 1)
    sack = lambda i: (i + 1) * 1000   # Sack n = i + 1, unit Kilo (scale 1000)
    return ints([3 * apple, sum(sack(i) for i in range(3)), 1000 + 5])


def case_generics_associated_type_extension():
    bias = 3
    return ints([10 * 2 + bias, 1 * 2 + bias])


# ---- generics ---------------------------------------------------------------------------------------------

def case_generics_where_multiple():
    foo, bar, bbar = 1, 2, 30
    return ints([foo + bar * 10 + bbar * 100, foo * 7 + bar, foo + bar + bbar])


def case_generics_where_associated():
    return ints([4 * 3, 11 * 3])


def case_generics_where_type_equality():
    def unbox(v):
        w = v + 1
        return v * 2 + w
    return ints([unbox(5), unbox(40), unbox(5) + unbox(40)])


def case_generics_default_type_argument():
    return ints([(1 + 2) * 5, (4 + 5 + 6) * 1, (7 + 8) * 1, (3 * 5) * 10 + 3 * 1])


def case_generics_infer_vector_size():
    d = [2, 4, 6]
    return ints([3, 6, 10, 3 * 10 + 2, d[0] + d[1] * 10 + d[2] * 100])


def case_generics_infer_matrix_size():
    return ints([23, 33 * 100 + 42, 6 * 10 + 12])


def case_generics_infer_array_size():
    return ints([4 + 5 + 6, sum(i * i for i in range(5)), 7 * 10 + 3, 24])


def case_generics_infer_nested():
    first_sum = lambda firsts, n: sum(firsts) * 10 + n
    return ints([3 * 10 + 2, first_sum([1, 2], 4), first_sum([1, 1, 5], 2)])


def case_generics_value_const_expr():
    fill = lambda n: sum(range(n + 1))
    nested = lambda n: (n + 1) * 2
    return ints([3 * 2, fill(4), int(5 / 2.0 * 10.0) * 100 + 7 * 3, nested(2), sum([1, 2, 3, 4, 5, 6])])


def case_generics_typealias():
    return ints([int(1.5 + 2.5) + 2 * 10, 1 + 2 + 3, 1 + 4, 7 * 10 + 8])


def case_generics_overload_specificity():
    # kind(A) is the non-generic 3, kind(B) the generic 1; arr(int[2]) the one-parameter generic 200, arr(float[2])
    # only the other 100; pair(1, 2) the one-parameter 20, pair(1, 2.5) the exact-typed pair<T, U> 10;
    # size(float3) the non-generic 30, size(float2) N = 2; pair(a, a) 20, pair(a, b) 10.
    return ints([3 * 10 + 1, 200 + 100, 20 * 100 + 10, 30 * 10 + 2, 20 + 10])


# ---- extensions -------------------------------------------------------------------------------------------

def case_generics_extension_blanket():
    bar = lambda foo: foo * 10 + foo
    return ints([bar(4), bar(7), bar(7) + 1, bar(4)])


def case_generics_extension_blanket_method():
    sq = lambda foo: foo * foo
    return ints([sq(3), sq(5) + 2, (sq(5) + 1) * 100 + (sq(3) + 1)])


def case_generics_extension_generic_struct():
    bar = 3 + 10
    return ints([bar, bar * 2, bar])


def case_generics_extension_where():
    show_box = lambda inner: inner * 10 + 1
    return ints([show_box(4), show_box(show_box(4)), show_box(4)])


def case_generics_extension_builtin_int():
    return ints([42, 43, int(1.5 * 2.0) + 1, 10])


def case_generics_extension_builtin_vector():
    r = [3, 2, 1]
    return ints([3 * 100 + 10, 2 * 10 + 4, r[0] * 100 + r[1] * 10 + r[2], 6])


def case_generics_extension_this():
    count = 1 + 4
    d = count + 10
    return ints([count, count + count, d * 100 + 0])


def case_generics_extension_shadowing():
    # Direct's own foo (0) and name() (1) win over the extensions'; Indirect only has the blanket foo (1); the
    # non-generic `extension Indirect` tag (20) wins over the blanket tag (10), which Direct gets.
    return ints([0 * 10 + 1, 0 * 10 + 1, 1 * 100 + (30 + 3), 10 * 100 + 20, 1 + 1])


def case_generics_extension_interface_methods():
    doubled = lambda foo: foo * 2
    return ints([doubled(6), doubled(4) + 1, (doubled(6) + 100) * 1000 + (doubled(4) + 100)])


def case_generics_static_const_generic_struct():
    plus_one = lambda v: v + 1
    return ints([plus_one(2) * 10 + plus_one(7), 2 * 3 * 100 + 5 * 3, plus_one(7) * 2])


def case_generics_interface_generic_method_partial():
    apply = lambda base, w, u: base + w * 10 + u
    return ints([apply(100, 2, 9) * 1000 + apply(100, 9, 2), apply(100, 9, 2)])


def case_generics_generic_interface_enumerable():
    return ints([sum(i * i for i in range(4)), 3 + 5, 21 + 21])


def case_generics_extension_builtin_more():
    return ints([int(2.0 * 10), 5 + 2, 1 + 100, (1 + 2 + 3) + (5 + 6)])


def case_generics_extension_one_application():
    return ints([8, 3, 4 + 8])
