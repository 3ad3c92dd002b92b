"""Models of the init-* programs: initialization (constructors, field defaults, initializer lists, memberwise
construction) and struct inheritance, with Slang's rules (user guide "Initializers", language reference
"Structures", proposal SP#004). Structs are modelled as dicts; constructors as Python functions."""


def case_init_default_ctor_local():
    def ctor0():
        return {'a': 10, 'b': 20}

    def ctor1(x):
        return {'a': x, 'b': x * 2}

    def ctor2(x, y):
        return {'a': x, 'b': y}

    c, d, e = ctor0(), ctor1(4), ctor2(5, 6)
    out = [c['a'], c['b'], d['b'], e['a'] * 10 + e['b']]
    c['a'] += 1
    f = ctor0()
    out.append(c['a'] + f['a'])
    return ints(out)


def case_init_partial_list_field_defaults():
    defaults = {'a': 0, 'b': 0, 'c': 0, 'd': 2}
    s = dict(defaults, a=7, b=8, c=9)
    m = {'x': 3, 'y': 4, 'z': 1.5, 'w': 0}
    m['x'] = 10
    return ints([s['a'], s['b'], s['c'], s['d'], m['x'], m['y'], int(m['z'] * 2.0), m['w']])


def case_init_generic_method_partial_explicit():
    five, seven = 5, 7

    def add(n, a, b):
        return n * 100 + a * 10 + b

    return ints([add(4, seven, five), add(2, five, five), add(4, five, five), add(3, seven, seven)])


class TestClass:
    def __init__(self, *args):
        self.a, self.b = 0, 2  # field default b = 2 applies before the body
        if len(args) == 0:
            self.a = 1
        elif len(args) == 1:
            self.a = args[0] * 10
        else:
            self.a, self.b = args


def case_init_list_calls_ctor():
    o1, o2, o3, o4, o5 = TestClass(), TestClass(42), TestClass(42, 43), TestClass(5, 6), TestClass()
    return ints([o1.a * 100 + o1.b, o2.a, o2.b, o3.a * 100 + o3.b, o4.a * 100 + o4.b, o5.a + o5.b])


def case_init_ctor_field_defaults():
    def settings(w):
        s = {'width': 640, 'height': 480, 'scale': 0.5, 'frames': 0}
        s['width'] = w
        s['frames'] = tdiv(s['width'], 10)
        return s

    s, t = settings(800), settings(100)
    return ints([s['width'], s['height'], int(s['scale'] * 4.0), s['frames'], t['height'] + t['frames']])


def case_init_ctor_overloads():
    def value(*args, floats=False, pair=False):
        if pair:
            return 4, args[0][0] * args[0][1]
        if len(args) == 1:
            return (2, int(args[0] * 2.0)) if floats else (1, args[0])
        z = args[2] if len(args) == 3 else 7
        return 3, args[0] + args[1] + z

    vals = [value(5), value(2.5, floats=True), value(1, 2), value(1, 2, 3), value((3, 4), pair=True), value(9, 1)]
    return ints([tag * 100 + v for tag, v in vals])


def case_init_default_ctor_field():
    def inner():
        return {'x': 5}

    def outer():
        return {'i': inner(), 'y': 3}

    a, b, c = outer(), outer(), outer()
    first, second = inner(), inner()
    z = 10 + first['x']
    second['x'] += 1
    return ints([a['i']['x'] * 10 + a['y'], b['i']['x'] * 10 + b['y'], c['i']['x'] * 10 + c['y'],
                 first['x'], second['x'], z])


def case_init_default_ctor_array():
    cells = [7, 7, 7]
    cells[1] = 1
    some = [2, 7, 7]
    plains = [(4, 0), (4, 0)]
    listed = [(1, 2), (3, 0), (4, 0)]
    grid = [[7, 7], [7, 7]]
    return ints([cells[0] + cells[1] * 10 + cells[2] * 100,
                 some[0] + some[1] * 10 + some[2] * 100,
                 plains[0][0] + plains[1][0] * 10,
                 listed[0][0] * 100 + listed[0][1] * 10 + listed[1][0],
                 listed[1][1] * 100 + listed[2][0] * 10 + listed[2][1],
                 grid[0][0] + grid[1][1]])


def case_init_empty_list_and_call():
    m = {'a': 11, 'b': 0, 'c': (1.5, 2.5), 'd': 0}
    return ints([m['a'], m['b'], int(m['c'][0] * 2.0 + m['c'][1] * 20.0), m['d'], m['a'] + m['b'],
                 m['a'] + int(m['c'][1] * 2.0), m['a'] + m['b'], 42])


def case_init_memberwise_call():
    def point(*args):
        p = [0, 9, 0.25]
        p[:len(args)] = args
        return p

    p, q = point(1, 2, 2.0), point(3)
    r = list(q)
    return ints([p[0] * 100 + p[1] * 10 + int(p[2]), q[0] * 100 + q[1], int(q[2] * 8.0), r[0] + r[1],
                 point(4, 5)[1] + point(6)[0], q[0] * 100 + q[1] * 10 + 2])


def case_init_list_nested():
    def inner(*args):
        v = [0, 8]
        v[:len(args)] = args
        return v

    def code(o):
        return o['i'][0] * 1000 + o['i'][1] * 100 + o['j'][0] * 10 + o['j'][1]

    a = {'i': inner(1, 2), 'j': inner(3, 4), 'k': 5}
    b = {'i': inner(1), 'j': inner(3), 'k': 6}
    c = {'i': inner(1, 2), 'j': inner(3), 'k': 6}  # {1, 2, 3} read flat
    e = {'i': inner(7), 'j': inner(), 'k': 6}
    return ints([code(a), a['k'], code(b), b['k'], code(c), c['k'], code(e), e['k']])


def case_init_list_flat_vectors():
    v, w = [1.0, 2.0], [3.0, 4.0]
    m = [v, w]
    p = v + [5.0, 6.0]
    q = [w[1]] + v
    flat = [x for row in m for x in row] + p[:2] + [7.0, 8.0]
    rows = [flat[0:4], flat[4:8]]
    bigflat = [1.0] + v + [4.0] + w
    big = [bigflat[0:2], bigflat[2:4], bigflat[4:6]]
    return floats([m[0][0], m[0][1], m[1][0], m[1][1], p[1] + p[2] * 10.0 + p[3] * 100.0, q[0] + q[2] * 10.0,
                   rows[0][3] + rows[1][0] * 10.0, rows[1][3], big[1][0] * 10.0 + big[2][1], big[0][1]])


def case_init_derived_members():
    def twice(x):
        return x * 2

    def summ(x, y):
        return x + y + twice(x)

    def read_base(x):
        return x * 3

    d = {'x': 4, 'y': 5}
    l = {'x': 1, 'y': 2, 'z': 3}
    b = l['x']
    out = [d['x'] + d['y'], twice(d['x']), summ(d['x'], d['y']), read_base(d['x']),
           summ(l['x'], l['y']) * 100 + l['z'], b + read_base(l['x'])]
    b = d['x']
    out.append(twice(b))
    return ints(out)


def case_init_derived_overload():
    # which(A) = 1, which(B) = 2: C's nearest base is B.
    return ints([1, 2, 2, 3 + 10])


def case_init_derived_conformance():
    def describe(area, sides):
        return area * 10 + sides

    r = describe(2 * 3, 4)
    s = describe(4 * 4 + 1000, 4)  # Square's own area
    t = describe(1 * 6, 4)         # Rect's methods through Tagged
    return ints([r, s, t, 9, 3 * 7])


def case_init_derived_init():
    def q(*args):
        v = [0, 4, 6]
        v[:len(args)] = args
        return v[0] * 100 + v[1] * 10 + v[2]

    return ints([22, 15, 22, q(1, 2, 3), q(7), q(8, 9), 4 * 10 + 6, 22])


def case_init_derived_mutating():
    total = 1
    total += 2
    out = [total]
    total += 3 + 3
    out.append(total)
    total += 100
    out.append(total)
    out.append(50)
    return ints(out)


def case_init_static_global_default():
    lo, hi, mid = -2, 9, 0.0
    hi += 1
    return ints([lo, hi + int(mid), 9 * 10 + 5])


def case_init_ctor_default_args():
    def rng(l=1, h=8):
        return l * 10 + h

    return ints([rng(), rng(), rng(3), rng(4, 5)])


def case_init_generic_struct():
    three = 3

    def value(scale, offset):
        return three * scale + offset

    return ints([value(10, 1), value(10, 5), 4 + three, 4])


def case_init_var_syntax():
    return ints([2 + 7, 5 * 10 + 3, 1 * 10 + 2])


def case_init_extension_ctor():
    def vec(v=None):
        return (6, 7) if v is None else (v, v * 2)

    return ints([x * 10 + y for x, y in [vec(2), vec(3), vec()]])


def case_init_derived_ctor():
    def square(c):
        sides, scale = 3, 0
        scale = 2           # Shape's __init() runs first
        sides = 4
        color = c + sides * scale
        return sides, scale, color

    s, t = square(1), square(5)
    return ints([s[0], s[1], s[2], t[0] * t[1] + t[2]])


def case_init_derived_buffer():
    # std430: Derived { Base _base (float3 p, 16 bytes); float q at 16 } is 32 bytes; padding stays 0.
    out = []
    for p, q in [((1.0, 2.0, 3.0), 4.0), ((5.0, 6.0, 7.0), 8.0)]:
        out += floats([2 * x for x in p]) + [0] + floats([sum(p) + q]) + [0, 0, 0]
    return out


def case_init_derived_generic():
    three = 3
    e_k, e_m, d_k, d_m = 4, 1, 2, 5
    return ints([three + e_k + e_k, (three + e_k) * 10 + e_m, three + d_k + d_m, (three + d_k) * 10,
                 three * 100 + d_k, three * 100 + e_k])
