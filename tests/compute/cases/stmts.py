# Models of the `stmts` family (statements and expressions, system values): tests/compute/stmts-*.slang.


def case_stmts_namespace_access():
    twice = lambda x: 2 * x
    scaled = lambda x: twice(x) * 7
    return ints([10, -6, 7, 8, scaled(3), scaled(twice(1))])


def case_stmts_namespace_nested():
    f = 101
    g = f + 10
    h = g + 1000
    more = h * 2
    return ints([f, g, h, f + 100, more, more - h])


def case_stmts_namespace_types():
    a, b = (1, 2), (4, 7)
    return ints([3, 11, (4 - 1) * (7 - 2), 9, 4 * 10 + 2, 15])


def case_stmts_namespace_using():
    return ints([3 * 16 + 5, 1 * 16 + 2, 42, 45])


def case_stmts_enum_cases():
    low, mid, high, top = 0, 1, 10, 11
    return ints([low, mid, high, top, mid, top + high * 2, -2, 0])


def case_stmts_enum_convert():
    return ints([10 - 3, 42, 13, 104, 2, 0, 12, 1])


def case_stmts_enum_compare():
    p, q = 5, 9
    return ints([1, 1, 1, 0, 0, 1, 0, sum(1 for i in range(10) if i >= 5)])


def case_stmts_enum_switch():
    return ints([0, 4, 3, 6, 100, 130])


def case_stmts_enum_storage():
    modes = [2, 0, 1, 2]
    table = [2, 0, 1]
    out = [table[m] for m in modes]
    out[3] += 4
    return ints(out)


def case_stmts_labeled_break():
    visits = 23
    found = next(a * 100 + b for a in range(1, 20) for b in range(1, 20) if a * b == 91)
    s = 0
    done = False
    for r in range(4):
        for c in range(4):
            if c > r:
                break
            if r == 3:
                done = True
                break
            s += 10 * r + c
        if done:
            break
    total = sum(3 * (rnd + 1) for rnd in range(3))
    odd = sum(n for n in range(10) if n % 2 == 1)
    return ints([visits, found, s, total, odd])


def case_stmts_labeled_break_kinds():
    counter = 0
    for c in [1, 1, 2, 1, 0]:
        if c == 0:
            break
        counter += 1 if c == 1 else 10
    w = steps = 0
    stop = False
    while True:
        k = 0
        while True:
            steps += 1
            if w * 3 + k >= 7:
                stop = True
                break
            k += 1
            if not k < 3:
                break
        if stop:
            break
        w += 1
    n = 0
    stop = False
    for a in range(4):
        for b in range(4):
            inner_break = False
            for c in range(4):
                if c == 2:
                    inner_break = True
                    break
                if a == 2:
                    stop = True
                    break
                n += 1
            if stop or inner_break:
                break
        if stop:
            break
    r = 0
    stop = False
    for i in range(5):
        for j in range(5):
            if i + j == 4:
                stop = True
                break
            r += 1
        if stop:
            break
    return ints([counter, w * 100 + steps, n, r, 50])


def case_stmts_matrix_swizzle_read():
    m = [[1, 2, 3], [4, 5, 6], [7, 8, 9]]
    b = [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12]]
    im = [[1, -2, 3], [-4, 5, -6]]
    return ints([m[0][0], m[1][2], m[0][0] * 10 + m[2][2], m[0][1] * 10 + m[2][0],
                 m[0][0] * 100 + m[1][1] * 10 + m[2][2], m[2][2] * 1000 + m[2][1] * 100 + m[2][0] * 10 + m[0][0],
                 im[1][1] + im[1][2] * 10, b[0][3] + b[2][3] * 100, b[1][3] * 10 + b[2][1], m[0][0] + m[1][1]])


def case_stmts_matrix_swizzle_write():
    m = [[1, 2, 3], [4, 5, 6], [7, 8, 9]]
    m[0][0] = 20
    m[1][2] += 100
    m[2][1] += 1
    out = [m[0][0], m[1][2], m[2][1]]
    m[0][1], m[1][0] = -1, -2
    out.append(m[0][1] * 10 + m[1][0])
    for k in range(3):
        m[k][k] *= 2
    out.append(m[0][0] + m[1][1] + m[2][2])
    m[0][2], m[2][0] = m[2][0], m[0][2]
    out.append(m[0][2] * 10 + m[2][0])
    out.append(3 * 10 + 4)
    im = [[50, 2], [3, 60]]
    im[0][1] -= 7
    out += [im[0][0] + im[1][1], im[0][1]]
    r = [[1, 2, 3], [2, 4, 6]]
    out.append(r[1][0] + r[1][1] * 10 + r[1][2] * 100)
    out += [m[2][2], r[1][2]]
    return ints(out)


def case_stmts_matrix_layout_read():
    r = [[1, 2, 3], [4, 5, 6]]
    cols = [[1, 2], [3, 4], [5, 6]]  # column j holds (c[0][j], c[1][j])
    c = [[cols[j][i] for j in range(3)] for i in range(2)]
    return ints([r[i][j] for i in range(2) for j in range(3)] + [c[i][j] for i in range(2) for j in range(3)])


def case_stmts_matrix_layout_write():
    m = [[1, 2, 3], [4, 5, 6]]
    r = [row[:] for row in m]
    c = [row[:] for row in m]
    c[0][2] = 30
    c[1][0] += 40
    c[1][1] += 1
    r[1][2] = 60
    c00 = c[0][0] + r[0][0] * 10
    c12 = c[1][2] + 100
    c[0][0], c[1][2] = c00, c12
    rows = r[0] + [0] + r[1] + [0]           # row_major: two float3 rows, 16 bytes apart
    columns = [c[i][j] for j in range(3) for i in range(2)]  # column_major: three float2 columns
    return floats(rows + columns + [0, 0])


def case_stmts_trailing_commas():
    return ints([6, 30, 1234, 321, 32, 31, 3])


def case_stmts_attributes():
    out = []
    for v in [3, 4, 5, 6]:
        acc = sum(v * v + k for k in range(3))
        while acc > 200:
            acc -= 100
        out.append(acc)
    return ints(out)


def case_stmts_empty_bodies():
    return ints([5, 2, 7])


def case_stmts_system_values_compute():
    out = [0] * 16
    for z in range(2):
        for y in range(2):
            for x in range(4):
                index = x + 4 * y + 8 * z
                out[index] = 1000 + x * 100 + y * 10
    return ints(out)


def case_stmts_enum_underlying():
    return ints([0xFFFFFFFF, 1, 0x80000000 // 65536, 2 * 10 + 3, 95, 1, 7, 1, 1, 0x7FFFFFFF])


def case_stmts_rwtexture_access():
    return ints([12, 0xFF, 0, 404, 808, 10, 25, 5 * 1000 + 35, 15, 4])


def case_stmts_scoped_generics_enums():
    return ints([5, 4 * 2 + 1 * 3, 4 + 3, 3, 2 + 1 + 4, 9, 8 + 7, 3])


def case_stmts_matrix_layout_arrays():
    def from_columns(w):  # a float2x2 stored as its two columns
        return [[w[0], w[2]], [w[1], w[3]]]
    c0, c1 = from_columns([1, 2, 3, 4]), from_columns([5, 6, 7, 8])
    r1 = [[5, 6], [7, 8]]
    out = [c1[0][0] * 1000 + c1[0][1] * 100 + c1[1][0] * 10 + c1[1][1],
           r1[0][0] * 1000 + r1[0][1] * 100 + r1[1][0] * 10 + r1[1][1], c0[1][0], c0[0][1] * 10 + c0[1][0]]
    c1 = [[10, 20], [30, 40]]
    c0[0][1] = 50
    c0 = [[v + 1 for v in row] for row in c0]
    out += [c1[1][0], c0[0][1]]
    columns = lambda m: [m[0][0], m[1][0], m[0][1], m[1][1]]
    words = columns(c0) + columns(c1) + [1, 2, 3, 4, 5, 6, 7, 8]
    return floats(words) + ints(out)


def case_stmts_static_methods():
    return ints([4, 15, 13, 37, 30 + 7])


def case_stmts_labeled_break_switches():
    def classify(a, b):
        if a == 0:
            if b == 0:
                return 1
            if b == 1:
                return 2 + 10
            return 3
        if a == 1:
            r = 0
            for i in range(10):
                r += i
                if r > 5:
                    return r
            return -1
        return 100
    return ints([classify(0, 0) * 100 + classify(0, 1), classify(0, 7), classify(1, 0), 5 + classify(2, 2)])


def case_stmts_enum_flags():
    mask = 1 | 4
    count = sum(1 for bit in (1, 2, 4) if (7 & ~2) & bit)
    return ints([mask, 1, 1, count, 300])


def case_stmts_matrix_layout_cbuffer():
    rows = [[1, 2], [3, 4]]
    cols = [[5, 7], [6, 8]]  # column c holds (cols[0][c], cols[1][c])
    return ints([rows[r][c] for r in range(2) for c in range(2)] + [cols[r][c] for r in range(2) for c in range(2)])


def case_stmts_namespace_shadowing():
    return ints([1, 10, 110, 110, 10])


def case_stmts_vk_attributes():
    r = [[1, 2], [3, 4]]
    c = [[1, 3], [2, 4]]
    return ints([30 * 3, 10 + 2, r[0][1], c[0][1], r[1][0] * 10 + c[1][0], 3])


def case_stmts_rwtexture_threads():
    out = [0] * 16
    for y in range(4):
        for x in range(4):
            out[x + 4 * y] = (x * 10 + y + 1) * 100 + 1
    return ints(out)


def case_stmts_matrix_swizzle_integer():
    m = [[1, 2], [3, 4], [5, 6]]
    out = [m[2][1] * 10 + m[0][1], m[0][0] * 100 + m[1][0] * 10 + m[2][0]]
    m[0][0], m[2][0] = -7, 9
    out.append(m[0][0] * 10 + m[2][0])
    u = [[1, 2], [3, 4]]
    u[1][1] *= 5
    u[0][1], u[1][0] = u[1][0], u[0][1]
    out += [u[1][1], u[0][1] * 10 + u[1][0], m[1][1]]
    return ints(out)
