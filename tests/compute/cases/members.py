"""Models of the members-*.slang programs: properties, subscripts, operator overloads, `func`, `let`/`var`,
static members and `This` (issue 12, item 3). Each models what its shader computes, step by step."""


# ---- properties -----------------------------------------------------------------------------------------

def case_members_property_get_set():
    flag = 0x00030011
    high = lambda: flag >> 16

    def set_high(v):
        nonlocal flag
        flag = (flag & 0xFFFF) + (v << 16)
    out = [high()]
    set_high(0x2A)
    out += [flag, high() + 1]
    set_high(high() * 2)
    out.append(flag)
    return ints(out)


def case_members_property_modern():
    kelvin = 300.0
    celsius = lambda: kelvin - 273.0
    times5 = lambda: int(celsius() * 9.0 + 160.0)
    out = [int(celsius())]
    kelvin = 100.0 + 273.0
    out += [int(kelvin), times5()]
    kelvin = -40.0 + 273.0
    out.append(times5())
    return ints(out)


def case_members_property_compound():
    raw, writes = 5, 0

    def set_value(v):
        nonlocal raw, writes
        raw = tdiv(v, 2)
        writes += 1
    value = lambda: raw * 2
    out = []
    set_value(value() + 6)
    out.append(raw)
    set_value(value() * 3)
    out.append(raw)
    set_value(value() + 1)
    out.append(raw)
    set_value(value() + 1)
    set_value(value() - 10)
    out.append(raw)
    for _ in range(3):
        set_value(value() - 1)
    return ints(out + [raw, writes])


def case_members_property_inside_type():
    w, h = 3, 4
    area = w * h
    doubled = area * 2 + area
    w = w + 2
    w = w + 1
    return ints([area, doubled, w, w * h])


def case_members_property_interface():
    # Tank: level = litres / 10 (set: litres = level * 10), maxLevel 9. Gauge: a field, maxLevel = level + 100.
    litres = 35
    level = tdiv(litres, 10) + 2
    litres = level * 10
    litres = (tdiv(litres, 10) + 1) * 10
    tank_max = 9
    gauge = 7 + 5
    gauge += 1
    gauge_max = gauge + 100
    return ints([tank_max, litres, gauge_max, gauge, tdiv(litres, 10), gauge + 100])


def case_members_property_generic():
    a = 4 + 10
    qa = 1.5 * 4.0
    v = 27 // 3
    return ints([a, int(qa), v, v * 3])


# ---- subscripts -----------------------------------------------------------------------------------------

def case_members_subscript_get_set():
    items = [0] * 4
    for i in range(4):
        items[i & 3] = i * 10
    items[5 & 3] = 77
    return ints([items[0], items[1], items[6 & 3] + items[3], items[1], items[3]])


def case_members_subscript_multi():
    cells = [0] * 12
    cursor = 7
    cells[2 * 3 + 1] = 5
    cells[3 * 3 + 2] = cells[2 * 3 + 1] + 1
    out = [cells[7], cells[11], cells[cursor]]
    cells[cursor] = 40
    out.append(cells[2 * 3 + 1])
    cursor = 0
    cells[cursor] = cells[3 * 3 + 2] * 2
    out.append(cells[0])
    out.append(cells[0])  # g[(1, 0)]: the comma operator's value, 0
    return ints(out)


def case_members_subscript_compound():
    bins = [0, 1, 2, 3]
    sets = 0

    def put(i, v):
        nonlocal sets
        bins[i] = v
        sets += 1
    put(1, bins[1] + 10)
    put(2, bins[2] * 7)
    put(3, bins[3] + 1)
    put(0, bins[0] - 1)
    put(2, bins[2] - 4)
    return ints(bins + [sets])


def case_members_subscript_ref():
    items = [[i, 10 * i] for i in range(3)]
    items[1][0] = 42
    items[2][1] += 5
    items[0][0] += 1
    items[0][1] = 99
    items[2] = [7, 8]
    return ints([items[1][0], items[1][1], items[0][0], items[0][1], items[2][0] * 100 + items[2][1], items[1][0]])


def case_members_subscript_overload():
    base = 3
    by_int = lambda i: base + i
    by_float = lambda f: base * 1000 + int(f * 10.0)
    by_int2 = lambda x, y: x * y
    return ints([by_int(4), by_float(2.5), by_int2(6, 7), by_int(5) + by_int2(3, 5)])


def case_members_subscript_interface():
    values = [1, 2, 3]

    def sum_and_bump():
        s = 0
        for i in range(3):
            s += values[i] * 2
            values[i] = tdiv(values[i] * 2 + 4, 2)
        return s
    first = sum_and_bump()
    out = [first, values[0], values[2]]
    out.append(sum_and_bump())
    return ints(out)


# ---- operators ------------------------------------------------------------------------------------------

def case_members_operator_free():
    add = lambda a, b: (a[0] + b[0], a[1] + b[1])
    sub = lambda a, b: (a[0] - b[0], a[1] - b[1])
    mul = lambda a, b: (a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0])
    a, b = (1, 2), (3, -4)
    c = sub(add(a, mul(b, a)), (1, 1))
    d = (a[0] * 3, a[1] * 3)
    e = (a[0] * 2 * 10, a[1] * 2 * 10)
    four = add(add(add(a, a), a), a)
    return ints([c[0], c[1], d[0] * 100 + d[1], e[0] * 100 + e[1], trem(four[0] + four[1], 5), 7 * 6 + 1])


def case_members_operator_member():
    a, b = 250, 75
    return ints([a + b, a * 3 + b, a - b - b, a + a])


def case_members_operator_unary():
    x = 0x0F
    inv = ~x & 0xFF
    neg = lambda v: (256 - v) & 0xFF
    return ints([inv, neg(x), x + 1000, (1 if x == 0 else 0) + 10, neg(inv)])


def case_members_operator_compare():
    a, b, c = (1, 4), (1, 10), (2, 0)
    lt = lambda p, q: p < q  # Python compares tuples lexicographically, as the shader's operator< does
    out = [(1 if lt(a, b) else 0) + (2 if lt(b, a) else 0) + (4 if lt(b, c) else 0),
           (1 if a == (1, 4) else 0) + (2 if a != b else 0) + (4 if c != c else 0),
           (1 if not lt(c, b) else 0) + (2 if not lt(a, b) else 0)]
    steps, major, minor = 0, 0, 0
    while lt((major, minor), (1, 3)):
        minor += 1
        if minor == 5:
            major, minor = major + 1, 0
        steps += 1
    out.append(steps)
    out.append(77 if (major, minor) == (1, 3) else 0)
    return ints(out)


def case_members_operator_compound():
    a, b = [1, 2], [10, 20]
    a = [a[0] + b[0], a[1] + b[1]]
    a = [a[0] * 2, a[1] * 2]
    out = [a[0] * 1000 + a[1]]
    a = [a[0] - 3, a[1] - 3]
    out.append(a[0] * 1000 + a[1])
    a = [a[0] * 2, a[1] * 2 + 1]
    out.append(a[0] * 1000 + a[1])
    item1 = [b[0] * 2, b[1] * 2]
    item0 = [b[0] * 3, b[1] * 3 + 1]
    return ints(out + [sum(item1), sum(item0)])


def case_members_operator_overloads():
    a = 2.0
    plus_feet = lambda m, ft: m + ft * 0.25
    x = 1.5
    return ints([int(a + a), int(plus_feet(a, 8.0)), int(a + 0.5 * 100.0), int(a + 3 * 1000.0),
                 int(plus_feet(a, 8.0) + a + 1000.0), int(x + x * 2.0)])


# ---- func, let/var, static, This ------------------------------------------------------------------------

def case_members_func_syntax():
    total = 1 + 6 + 7
    side = 1 + 2 + 1
    score = lambda s: s * s * 10 + 4
    return ints([3 + 4, 5 + 10, total, 21 * 2, side * side, score(side), score(1)])


def case_members_let_var():
    k = 7
    count = sum(range(k))
    w_z = 3.0 * 0.5
    u = 5
    return ints([count, 3 * (k * 2), int(w_z * 10.0), 4 * 100 + 40, (u << 3) - u, 5])


def case_members_static():
    issued = 0

    def next_id():
        nonlocal issued
        issued += 1
        return 100 + issued
    a = next_id()
    b = next_id()
    out = [a, b, issued, 21 * 2, a + 100 + 2]
    issued = 10
    out.append(next_id() + 100)
    return ints(out)


def case_members_this_type():
    spans = [(3, 5), (-2, 1), (4, 9)]
    lo = min([1000] + [s[0] for s in spans])
    hi = max([-1000] + [s[1] for s in spans])
    return ints([lo, hi, (3 + 10) * 100 + (5 + 10), 1000])


def case_members_operator_call():
    c0, c1, c2 = 1, 2, 3
    p = lambda x: c0 + c1 * x + c2 * x * x
    return ints([p(2), c0, p(-1) * 10 + p(0), p(1) + p(3)])


def case_members_operator_generic():
    swap = lambda p: (p[1], p[0])
    plus = lambda x, y: (x[0], y[1])

    def turn(p, n):
        for _ in range(n):
            p = swap(p)
        return p
    p, q = (3, 4), (5, 6)
    r = plus(p, swap(q))
    s = plus(turn(p, 3), q)
    f = (0.5, 1.25)
    g = plus(swap(f), turn(f, 2))
    return ints([r[0] * 10 + r[1], s[0] * 10 + s[1], int(g[0] * 4.0), int(g[1] * 8.0), turn(p, 2)[0]])


def case_members_property_implied_get():
    apple = (7, 180)
    count = 3
    crate = (900 + count, count * 150)
    describe = lambda item: item[0] * 1000 + item[1]
    return ints([describe(apple), describe(crate), apple[0] + crate[0], crate[1]])


def case_members_subscript_generic():
    items = [i + 1 for i in range(3)]
    items[4 % 3] += 10
    f = [1.5, 0.0]
    f[1] = f[0] * 3.0
    slot = [[1, 2], [3, 4]]
    slot[1][1] += slot[0][0]
    return ints([items[0] * 100 + items[1] * 10 + items[2], int(f[1] * 2.0), slot[1][1], slot[1][0] + slot[0][1],
                 3 * 10 + 2])


def case_members_let_global():
    count, scale, kmax, n = 4, 2.5, 9, 3
    values = [i * i for i in range(count)]
    weights = [scale * j for j in range(n)]
    return ints([values[count - 1], int(weights[2] * 2.0), kmax + count, n * count])


def case_members_this_construct():
    half = (1, 2)
    b = (3, 4)
    times = lambda x, y: (x[0] * y[0], x[1] * y[1])
    inverted = lambda x: (x[1], x[0])
    c = times(half, b)
    d = inverted(c)
    return ints([c[0] * 100 + c[1], d[0] * 100 + d[1], times(b, b)[1], inverted(times(half, half))[0]])


def case_members_operator_interface():
    a, b, c = 5, 4, 6
    x, y = 12, 10
    mod_sum = ((a + b) % 7 + c) % 7
    xor_sum = x ^ y ^ x
    inverse = lambda v: (7 - v) % 7
    mod_inverse_ok = 1 if (a + inverse(a)) % 7 == 0 else 0
    xor_inverse_ok = 1 if (x ^ x) == 0 else 0
    return ints([mod_sum, xor_sum, mod_inverse_ok + xor_inverse_ok * 10, inverse(b)])
