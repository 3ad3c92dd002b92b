"""Models of the generics2-*.slang programs: the core interfaces' requirement methods, matrices as IArithmetic,
defaults of type parameters, and Slang's conversion ranking in overload resolution. Restated here from each
program's own logic (and Slang's core-module definitions), never from Facet's output."""


def case_generics2_core_methods_scalar():
    a, b = 17, -5
    cmp = (1 if a < b else 0) | (2 if b < a else 0) | (4 if a <= 17 else 0) | (8 if a == 17 else 0) | (16 if a == b else 0)
    u = 0xF0
    z = 0
    logic_int = int(bool(a) and bool(0)) + int(bool(a) or bool(0)) * 10 + int(not a) * 100 + int(not z) * 1000
    t, fl = True, False
    logic_bool = (1 if t and fl else 0) + (2 if t or fl else 0) + (4 if not t else 0) + (8 if not fl else 0)
    x, y = 2.5, 0.75
    big = 4000000000
    return ints([a + b, a - b, a * b, tdiv(a, b), trem(a, b), -b, cmp,
                 ((u << 4) | 3), (((u >> 2) & 0x1C) ^ 1), ~a, logic_int, logic_bool,
                 int((x * y + x / 0.5) * 100), int(x * 4.0 + math.fmod(x, 1.0) * 10),
                 big, u + a + int(x * 2)])


def case_generics2_core_methods_vector():
    v, w = [1.0, 2.0, 3.0], [4.0, 0.5, -2.0]
    s = [(v[k] + w[k]) * v[k] for k in range(3)]
    p, q = [7, -9], [2, 4]
    r = [tdiv(p[k], q[k]) - (-q[k]) for k in range(2)]
    cmp = (1 if v[0] < w[0] else 0) | (2 if w[0] < v[0] else 0) | 4 | \
          (8 if v == [1.0, 2.0, 4.0] else 0) | (16 if v[0] <= 1.0 else 0)
    m = [0xF0, 0x0F]
    bb = [True, False]
    return ints([int(s[0]), int(s[1]), int(s[2]), r[0] * 100 + r[1], cmp, int(w[0] * 10), int(v[2] * 0.5 * 10),
                 ((m[1] << 4) | m[1]), p[0], (1 if not bb[1] else 0) + (2 if bb[0] and True else 0)])


def case_generics2_core_methods_generic():
    def combine_i(a, b):
        return tdiv((a + b) * (a - b), b) + (-b)

    def combine_f(a, b):
        return (a + b) * (a - b) / b + (-b)
    c = [combine_f(6.0, 2.0), combine_f(9.0, 3.0)]
    flags = (1 if 1 < 2 else 0) | (2 if 2.0 < 1.0 else 0) | (4 if 1 < 2 else 0) | 8 | 0 | 32
    return ints([combine_i(9, 3), int(combine_f(6.0, 2.0)), int(c[0]) * 100 + int(c[1]), flags,
                 3000000000, 8, int(1.5 * 3.0 * 2), int(3 * 3.0), (5 << 2) ^ 5, (3 << 2) ^ 3])


def case_generics2_matrix_arithmetic():
    m = [[1, 2, 3], [4, 5, 6], [7, 8, 9]]
    n = [[9, 8, 7], [6, 5, 4], [3, 2, 1]]
    el = lambda f, x, y: [[f(x[r][c], y[r][c]) for c in range(len(x[0]))] for r in range(len(x))]
    add = el(lambda a, b: a + b, m, n)
    prod = el(lambda a, b: a * b, m, n)
    t = [[1, 2], [3, 4]]
    q = el(lambda a, b: a + b, [[1] * 3] * 2, [[0, 1, 2], [3, 4, 5]])
    return ints([add[1][2], prod[0][1], prod[2][0], t[1][1] * 2, m[0][0] - n[0][0], -m[2][2],
                 1 if m[0][0] < n[0][0] else 0, prod[1][1], q[1][2], m[1][0] * 2, m[0][0]])


def case_generics2_default_init_generic():
    with_init = 9          # the __init() body overrides the field default 5
    defaults = (4, 7)
    sized = 3 * 2
    outer = with_init * 10 + 3
    return ints([with_init, with_init, 0 + 1, defaults[0] * 10 + defaults[1], 0 + 2, sized, outer, 0 + 8])


def case_generics2_uint_overload():
    # Slang's costs: uint->int 300 < int->float 400; bool->int 120 < 400; int->uint 250 < 400;
    # (uint, int) -> (int, int) 300 < (float, float) 800; uint3 -> int3 elementwise as uint -> int.
    pick_u, pick_b, pick_f, sel_i, two, vec = 1, 1, 2, 3, 5, 7
    return ints([pick_u, pick_b, pick_f, sel_i, two, vec, pick_u * 10 + 1])


def case_generics2_value_expressions():
    def grid_fill(n, m):
        return (n * m) * 100 + (n // 2 + 1)
    return ints([grid_fill(2, 3), 3 << 1, (1 if 1 > 2 else 2) * 10 + (5 if 5 > 2 else 2), 4 * 2 + 1, 2 * 2 - 2,
                 grid_fill(3, 4), 7 % 3 + 3, 5, (3 * 2 + (1 if 3 > 2 else 0)) * 100 + (3 * 2 + 1)])
